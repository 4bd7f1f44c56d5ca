package org.autoid.pose.app.gui.feed;

import org.autoid.pose.app.gui.model.FrameResult;
import org.autoid.pose.app.gui.model.FrameSink;
import org.autoid.pose.core.autoid.Epc;
import org.autoid.pose.core.autoid.ObjectInfo;
import org.autoid.pose.core.geometry.CameraParams;
import org.autoid.pose.core.geometry.Side;
import org.autoid.pose.core.sim.RenderedScene;
import org.autoid.pose.core.sim.SceneRenderer;
import org.autoid.pose.core.sim.SceneSpec;
import org.autoid.pose.station.AntennaField;

import java.util.List;

/**
 * The renderer alone ("renderer only", no station): one background thread that renders the box at its current pose
 * ({@link #setBoxPose}, set by the table view), detects, solves and posts each frame to the sink,
 * at most {@code maxFps} frames a second. Also plays a simulated reader: the box's EPC is in the
 * field while its centre is inside the station's antenna field ({@link #FIELD}).
 */
public final class SimulatedFeed implements Feed {
    /** The simulated antenna field: the station's ({@link AntennaField#DEFAULT}), so both agree. */
    public static final AntennaField FIELD = AntennaField.DEFAULT;

    /** A box pose on the table: side up, centre (x, y) in metres, yaw in degrees. */
    public record BoxPlacement(Side sideUp, double x, double y, double yawDeg) {}

    private final FrameSink sink;
    private final ObjectInfo info;
    private volatile CameraParams camera;
    private volatile BoxPlacement placement;
    private final PacedThread thread;
    private FrameProcessor proc;
    private String epc;
    private boolean inField, first = true;

    public SimulatedFeed(FrameSink sink, ObjectInfo info, CameraParams camera, BoxPlacement start, double maxFps) {
        this.sink = sink; this.info = info; this.camera = camera; this.placement = start;
        this.thread = new PacedThread("gui-simulated-feed", maxFps);
    }

    @Override public boolean simulated() { return true; }
    @Override public void setCamera(CameraParams cam) { camera = cam; }

    /** Any thread: the box pose the next frame renders (latest wins). */
    public void setBoxPose(BoxPlacement p) { placement = p; }

    public BoxPlacement boxPose() { return placement; }

    @Override
    public void start() { thread.start(this::open, this::step); }

    private boolean open() {
        proc = new FrameProcessor(camera);
        sink.objectInfo(info);
        sink.readerState("reader: simulated (field r = " + (int) Math.round(FIELD.radius() * 1000) + " mm at (" + (int) Math.round(FIELD.x() * 1000)
                + ", " + (int) Math.round(FIELD.y() * 1000) + ") mm)");
        epc = info.epc().map(Epc::toPureUri).orElse("(no EPC in the PML)");
        return true;
    }

    private void step() {
        long t0 = System.nanoTime();
        try {
            CameraParams cam = camera;
            BoxPlacement p = placement;
            proc.setCamera(cam);
            SceneSpec spec = SceneSpec.builder().camera(cam).box(info.dimensions())
                    .resting(p.sideUp(), p.x(), p.y(), p.yawDeg()).supersampling(2).noiseSigma(2).seed(7).build();
            RenderedScene scene = SceneRenderer.render(spec);
            long rendered = System.nanoTime();
            FrameResult r = proc.process(scene.image(), info, "render", rendered - t0, "simulator", scene.truth());
            sink.accept(r);
            sink.cameraState("camera: simulator " + cam.width() + "x" + cam.height());
            boolean in = FIELD.contains(p.x(), p.y());
            if (first || in != inField) sink.readerField(in ? List.of(epc) : List.of());
            inField = in;
            first = false;
        } catch (RuntimeException e) {
            sink.error("simulator: " + e.getMessage());
            sink.cameraState("camera: simulator error");
        }
    }

    @Override
    public void close() { thread.close(); }
}

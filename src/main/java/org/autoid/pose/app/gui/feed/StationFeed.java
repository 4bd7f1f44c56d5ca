package org.autoid.pose.app.gui.feed;

import org.autoid.pose.app.gui.model.FrameResult;
import org.autoid.pose.app.gui.model.FrameSink;
import org.autoid.pose.core.autoid.Epc;
import org.autoid.pose.core.geometry.CameraParams;
import org.autoid.pose.core.pose.FramePose;
import org.autoid.pose.core.sim.GroundTruth;
import org.autoid.pose.core.vision.DetectionResult;
import org.autoid.pose.station.BuiltStation;
import org.autoid.pose.station.CameraEvent;
import org.autoid.pose.station.FrameEvent;
import org.autoid.pose.station.FrameInfo;
import org.autoid.pose.station.NoTagEvent;
import org.autoid.pose.station.ObjectInfoEvent;
import org.autoid.pose.station.ReaderEvent;
import org.autoid.pose.station.Station;
import org.autoid.pose.station.StationEvent;
import org.autoid.pose.station.TagArrivedEvent;
import org.autoid.pose.station.TagDepartedEvent;
import org.autoid.pose.station.TagResult;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.function.LongFunction;

/**
 * The live {@link Station} as a feed: owns the station, maps its events to the model's
 * {@link FrameSink} on the station's event thread (the sink only stores the latest value and
 * coalesces onto the FX thread, so the event thread never blocks). Frame events become
 * {@link FrameResult}s (the first tag's pose, or why there is none), arrivals/departures the reader
 * field, lookups the object's PML data or an error, camera/reader events the state texts.
 * {@link #close()} closes the built station (the station, its source and reader, what the builder opened).
 */
public final class StationFeed implements Feed {
    private final FrameSink sink;
    private final Station station;
    private final LongFunction<GroundTruth> truth;
    private final boolean simulated;
    private final BuiltStation built;
    private final String label;
    /** (issue 13) the simulated table's truth per box of a frame seq, or null. */
    private volatile java.util.function.LongFunction<List<org.autoid.pose.adapter.camera.SimulatedTableCamera.BoxTruth>> boxTruth;
    /** epc hex → shown text, in arrival order; only touched on the station's event thread. */
    private final Map<String, String> fieldEpcs = new LinkedHashMap<>();
    private boolean started;
    /**
     * Set when {@link #close()} starts: the window has moved on to the next source while this one
     * stops (off the FX thread), so what the stopping station still says is not posted.
     */
    private volatile boolean closing;

    /**
     * @param truth     the simulator's ground truth of a frame seq, or null for real sources
     * @param simulated whether the table view may move the box (the simulated station)
     * @param built     the station and what was opened for it (closed with this feed)
     * @param label     the source shown in {@link FrameResult#source()} ("simulator" for the simulated station)
     */
    public StationFeed(FrameSink sink, BuiltStation built, LongFunction<GroundTruth> truth, boolean simulated, String label) {
        this.sink = sink;
        this.truth = truth;
        this.simulated = simulated;
        this.built = built;
        this.label = label;
        this.station = built.station();
        station.addListener(this::onEvent);
    }

    /** (issue 13) Adds the simulated table's truth per box to every frame result. */
    public StationFeed withBoxTruth(java.util.function.LongFunction<List<org.autoid.pose.adapter.camera.SimulatedTableCamera.BoxTruth>> boxes) {
        this.boxTruth = boxes;
        return this;
    }

    public Station station() { return station; }

    @Override public boolean simulated() { return simulated; }

    /** The station's camera is fixed when it is built; new parameters take effect when the source is chosen again. */
    @Override public void setCamera(CameraParams camera) { }

    @Override
    public synchronized void start() {
        if (started) return;
        started = true;
        sink.error(null);
        sink.cameraState("camera: starting " + station.sourceName());
        sink.readerState("reader: connecting");
        sink.readerField(List.of());
        station.start();
    }

    private void onEvent(StationEvent e) {
        if (closing) return;
        try {
            if (e instanceof FrameEvent fe) {
                sink.accept(result(fe));
            } else if (e instanceof TagArrivedEvent a) {
                fieldEpcs.put(a.tag().epcHex(), a.epc().map(Epc::toPureUri).orElse(a.tag().epcHex() + " (unknown scheme)"));
                sink.readerField(List.copyOf(fieldEpcs.values()));
            } else if (e instanceof TagDepartedEvent d) {
                fieldEpcs.remove(d.lastSeen().epcHex());
                sink.readerField(List.copyOf(fieldEpcs.values()));
            } else if (e instanceof ObjectInfoEvent o) {
                if (o.ok()) {
                    sink.objectInfo(o.info().get());
                } else {
                    sink.error("ONS/PML lookup for " + o.epcHex() + ": " + o.error());
                }
            } else if (e instanceof CameraEvent c) {
                String msg = c.message() == null || c.message().isBlank() ? "" : ": " + c.message();
                sink.cameraState("camera: " + c.state().name().toLowerCase(java.util.Locale.ROOT).replace('_', ' ')
                        + " — " + c.source() + msg);
                if (c.state() == CameraEvent.State.STREAMING) sink.error(null);
                else sink.error("camera source: " + (msg.isEmpty() ? c.state().name().toLowerCase(java.util.Locale.ROOT) : c.message()));
            } else if (e instanceof ReaderEvent r) {
                sink.readerState("reader: " + r.status());
                if (r.readError() != null && !r.readError().isBlank()) sink.error("reader: " + r.readError());
            }
        } catch (RuntimeException ex) {
            sink.error("station: " + ex.getMessage());
        }
    }

    private FrameResult result(FrameEvent fe) {
        FrameInfo f = fe.frame();
        List<TagResult> results = fe.results();
        FramePose pose = null;
        String state = null;
        if (!results.isEmpty()) {
            TagResult r = results.get(0);
            String words = r.status().word + (r.message().isEmpty() ? "" : ": " + r.message());
            pose = r.pose() != null ? r.pose() : FramePose.error(words);
            // Waiting for a lookup, no marker, two candidates: states of the table, not failures.
            if (r.pose() == null && (r.status() == TagResult.Status.LOOKUP_PENDING || r.status() == TagResult.Status.NO_MARKER
                    || r.status() == TagResult.Status.AMBIGUOUS)) state = words;
            else if (r.pose() != null) state = FrameResult.stateOf(r.pose());
        }
        if (pose == null) {
            state = fe instanceof NoTagEvent ? "no tag in the reader's field" : "no pose";
            pose = FramePose.error(state);
        }
        List<FrameResult.StageTime> t = new ArrayList<>();
        FrameInfo.Timings tm = f.timings();
        t.add(stage(simulated ? "render" : "capture", tm.captureMs()));
        t.add(stage("wait", tm.waitMs()));
        DetectionResult det = f.detection();
        if (det != null) {
            long[] st = det.stageNanos();
            for (int i = 0; i < st.length && i < DetectionResult.STAGES.length; i++) t.add(new FrameResult.StageTime(DetectionResult.STAGES[i], st[i]));
        } else {
            t.add(stage("detect", tm.detectMs()));
        }
        t.add(stage("pose", tm.poseMs()));
        String src = label != null ? label : f.name() != null ? fileName(f.name()) : f.source() + "#" + f.seq();
        return new FrameResult(f.image(), station.config().camera(), det, pose, t, src,
                truth == null ? null : truth.apply(f.seq()), f.seq(), state, results,
                boxTruth == null ? List.of() : boxTruth.apply(f.seq()));
    }

    /** A folder's frames are named by their paths; the window shows the file's name. */
    private static String fileName(String name) {
        int cut = Math.max(name.lastIndexOf('/'), name.lastIndexOf(java.io.File.separatorChar));
        return name.substring(cut + 1);
    }

    private static FrameResult.StageTime stage(String name, double ms) {
        return new FrameResult.StageTime(name, Math.round(ms * 1e6));
    }

    @Override
    public void close() {
        closing = true;
        built.close();
    }
}

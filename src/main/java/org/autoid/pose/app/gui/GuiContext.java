package org.autoid.pose.app.gui;

import javafx.beans.property.BooleanProperty;
import javafx.beans.property.ObjectProperty;
import javafx.beans.property.SimpleBooleanProperty;
import javafx.beans.property.SimpleObjectProperty;
import org.autoid.pose.adapter.pml.PmlClient;
import org.autoid.pose.app.gui.feed.Feed;
import org.autoid.pose.app.gui.feed.SimulatedFeed;
import org.autoid.pose.app.gui.feed.SimulatedFeed.BoxPlacement;
import org.autoid.pose.app.gui.model.LiveModel;
import org.autoid.pose.core.autoid.ObjectInfo;
import org.autoid.pose.core.geometry.CameraParams;

import javafx.application.Platform;
import org.autoid.pose.adapter.camera.FolderFrameSource;
import org.autoid.pose.adapter.camera.FrameSource;
import org.autoid.pose.adapter.camera.MjpegFrameSource;
import org.autoid.pose.adapter.camera.SimulatedCamera.Placement;
import org.autoid.pose.adapter.camera.WebcamFrameSource;
import org.autoid.pose.adapter.ons.OnsResolver;
import org.autoid.pose.adapter.ons.StaticOnsTable;
import org.autoid.pose.adapter.reader.BriReader;
import org.autoid.pose.adapter.reader.BriReaderConfig;
import org.autoid.pose.adapter.reader.TagReader;
import org.autoid.pose.adapter.reader.sim.BriSimulator;
import org.autoid.pose.adapter.reader.sim.SimTag;
import org.autoid.pose.app.gui.feed.StationFeed;
import org.autoid.pose.station.SimulatedStation;
import org.autoid.pose.station.StationConfig;

import java.io.IOException;
import java.net.URI;
import java.nio.file.Path;
import java.time.Duration;
import java.util.List;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.RejectedExecutionException;

/**
 * The controllers' shared application state (FX thread): the model, the active feed, the camera
 * parameters and the embedded PML's object. Switching the camera source closes the old feed and
 * starts the new one; the model stays.
 *
 * <p>The FX thread never waits for a device: stopping a feed (a station joins its threads and
 * closes its camera and reader, seconds at worst) and starting the next one run on one background
 * thread, in the order asked, so a new source is opened only after the old one has let go; the
 * view says "stopping…" meanwhile.
 */
public final class GuiContext implements AutoCloseable {
    /** The embedded PML of the paper's box (the GUI's own feeds; station sources get it through ONS → PML). */
    public static final String EMBEDDED_PML = "classpath:/autoid/box.pml";

    private final LiveModel model = new LiveModel();
    private final GuiOptions options;
    private final ObjectInfo info;
    private final ObjectProperty<CameraParams> camera = new SimpleObjectProperty<>(this, "camera");
    /** Opens the running folder, MJPEG or webcam station's source again (null for the simulated sources). */
    private Runnable restartLive;
    private final ObjectProperty<BoxPlacement> placement = new SimpleObjectProperty<>(this, "placement");
    private final BooleanProperty simulated = new SimpleBooleanProperty(this, "simulated");
    private Feed feed;
    /** Stops and starts feeds off the FX thread, one at a time, in the order asked. */
    private final ExecutorService devices = Executors.newSingleThreadExecutor(r -> {
        Thread t = new Thread(r, "gui-devices");
        t.setDaemon(true);
        return t;
    });
    private SimulatedStation simStation;
    /** Reader choice for station sources: "simulator", "tcp", "serial"; its argument (host[:port], port name). */
    private volatile String readerKind = "simulator", readerArg = "";
    /** ONS: null for the embedded table, else a DNS server host:port. */
    private volatile String onsServer;

    public GuiContext(GuiOptions options) {
        this.options = options;
        this.info = new PmlClient().load(URI.create(EMBEDDED_PML));
        camera.set(options.camera());
        placement.set(options.start());
    }

    public LiveModel model() { return model; }
    public ObjectInfo objectInfo() { return info; }
    public GuiOptions options() { return options; }
    public ObjectProperty<CameraParams> cameraProperty() { return camera; }
    public ObjectProperty<BoxPlacement> placementProperty() { return placement; }
    public BooleanProperty simulatedProperty() { return simulated; }
    public Feed feed() { return feed; }

    /**
     * The camera the simulated scenes are rendered through: the simulated station's own (the paper's
     * rig at the settings' image size: the station fixes its camera when it is built), else the
     * camera settings (the renderer-only feed renders through them; for real sources they are all
     * there is). The calibration wizard's simulated sheet uses it, so a fit can recover it.
     */
    public CameraParams simulatedCamera() {
        return simStation != null ? simStation.cameraParams() : camera.get();
    }

    /**
     * The default source: the live station on the simulated rig (simulated camera and BRI reader
     * sharing one scene, ONS/PML through the embedded table), the box at the table view's placement.
     */
    public void useSimulator() {
        useStationSimulator();
    }

    /** The GUI's own renderer without the station (no reader, no ONS): frames rendered, detected and solved on one thread. */
    public void useRendererOnly() {
        SimulatedFeed sim = new SimulatedFeed(model, info, camera.get(), placement.get(), options.fps());
        switchTo(sim, true);
    }

    /** The station on a folder of frames, played in name order in a loop (the reader chosen in the devices panel). */
    public void useFolder(Path folder) {
        model.error(null);
        model.cameraState("camera: opening folder " + folder);
        FrameSource src;
        try {
            src = FolderFrameSource.of(folder, Math.min(options.fps(), 8), true);
        } catch (IOException e) {
            // A refused choice stops a running live source, as for a refused MJPEG URL.
            if (!simulated.get()) stopFeed();
            model.error("camera source: " + e.getMessage());
            model.cameraState("camera: none");
            return;
        }
        useStationOn(src, "folder " + folder, () -> useFolder(folder));
    }

    /** Reader for the station sources that follow: "simulator", "tcp" (host[:port]) or "serial" (port name). */
    public void setReader(String kind, String arg) { readerKind = kind; readerArg = arg == null ? "" : arg.trim(); }

    /** ONS for the station sources that follow: null or blank for the embedded table, else a DNS server host:port. */
    public void setOnsServer(String hostPort) { onsServer = hostPort == null || hostPort.isBlank() ? null : hostPort.trim(); }

    /** The live station on the simulated rig (simulated camera and reader, the box at the table view's placement). */
    public void useStationSimulator() {
        CameraParams cam = camera.get();
        SimulatedStation ss = new SimulatedStation(SimulatedStation.scene(cam.width(), cam.height(), 2), options.fps(),
                SimulatedFeed.FIELD, SimulatedStation.SAMPLE_EPC_HEX, toPlacement(placement.get()));
        try {
            TagReader reader = "simulator".equals(readerKind) ? ss.newInProcessReader() : realReader();
            // The simulator renders through its own camera (the paper's rig: the "real" camera); poses
            // are solved with the camera settings, as on real hardware, so a calibration shows — and so
            // does a wrong camera.json.
            StationFeed f = new StationFeed(model, config(ss.camera(), reader, cam), ss.camera()::truthOf, true, ss, "simulator");
            switchTo(f, true);
            simStation = ss;
        } catch (RuntimeException e) {
            ss.close();
            model.error("station: " + e.getMessage());
        }
    }

    /** The station on an MJPEG stream (the reader chosen in the devices panel). */
    public void useMjpeg(String url) {
        URI uri;
        try {
            uri = URI.create(url.trim());
            if (uri.getScheme() == null || !uri.getScheme().startsWith("http") || uri.getHost() == null)
                throw new IllegalArgumentException("not an http:// URL");
        } catch (IllegalArgumentException e) {
            // The choice replaces a running stream even when it is refused: a failing stream left
            // running would keep overwriting this message with its own reconnect errors.
            if (feed != null && !simulated.get()) {
                stopFeed();
                model.cameraState("camera: none");
            }
            model.error("camera source: '" + url + "' is not an MJPEG URL (" + e.getMessage() + ")");
            return;
        }
        model.error(null);
        model.cameraState("camera: connecting to " + uri);
        useStationOn(new MjpegFrameSource(uri), "MJPEG " + uri, () -> useMjpeg(url));
    }

    /** The station on webcam {@code index}; opening it (and its driver's discovery) runs off the FX thread. */
    public void useWebcam(int index) {
        model.error(null);
        model.cameraState("camera: opening webcam " + index);
        CameraParams cam = camera.get();
        Thread t = new Thread(() -> {
            try {
                FrameSource src = WebcamFrameSource.open(index, cam.width(), cam.height());
                Platform.runLater(() -> useStationOn(src, "webcam " + index, () -> useWebcam(index)));
            } catch (Throwable e) {
                model.error("camera source: webcam " + index + ": " + e.getMessage());
                model.cameraState("camera: no webcam");
            }
        }, "gui-webcam-open");
        t.setDaemon(true);
        t.start();
    }

    private void useStationOn(FrameSource src, String label, Runnable reopen) {
        BriSimulator bs = null;
        try {
            TagReader reader;
            if ("simulator".equals(readerKind)) {
                // a real camera with the simulated reader: the sample tag is always in the field
                bs = new BriSimulator();
                bs.setTags(List.of(SimTag.of(SimulatedStation.SAMPLE_EPC_HEX, 1)));
                reader = bs.newInProcessReader(BriReaderConfig.defaults());
            } else {
                reader = realReader();
            }
            switchTo(new StationFeed(model, config(src, reader, camera.get()), null, false, bs, null), false);
            restartLive = reopen;
        } catch (RuntimeException e) {
            src.close();
            if (bs != null) bs.close();
            model.error("station: " + e.getMessage());
        }
    }

    private TagReader realReader() {
        if (readerArg.isEmpty()) throw new IllegalArgumentException("reader: give a " + ("tcp".equals(readerKind) ? "host[:port]" : "serial port"));
        return "tcp".equals(readerKind) ? BriReader.tcp(readerArg, BriReaderConfig.defaults()) : BriReader.serial(readerArg);
    }

    private StationConfig config(FrameSource src, TagReader reader, CameraParams cam) {
        OnsResolver ons = onsServer == null ? StaticOnsTable.embedded()
                : OnsResolver.dns(OnsResolver.parseServer(onsServer), Duration.ofSeconds(2), "onsepc.com");
        return StationConfig.builder(src, reader, cam).ons(ons).build();
    }

    private static Placement toPlacement(BoxPlacement p) {
        return Placement.at(p.sideUp(), p.x(), p.y(), p.yawDeg());
    }

    private void switchTo(Feed f, boolean sim) {
        stopFeed();
        simStation = null;
        restartLive = null;
        feed = f;
        simulated.set(sim);
        onDevices(f::start, "starting the source");
    }

    /** A feed built elsewhere becomes the active one (tests: a station on an instrumented source). FX thread. */
    void useFeed(Feed f, boolean sim) {
        switchTo(f, sim);
    }

    /** Hands the active feed to the device thread to stop; the view says so until the next feed starts. FX thread. */
    private void stopFeed() {
        Feed old = feed;
        feed = null;
        if (old == null) return;
        model.cameraState("camera: stopping…");
        onDevices(old::close, "stopping the source");
    }

    private void onDevices(Runnable r, String what) {
        try {
            devices.execute(() -> {
                try {
                    r.run();
                } catch (RuntimeException e) {
                    model.error(what + ": " + e.getMessage());
                }
            });
        } catch (RejectedExecutionException e) {
            // the window is closed: nothing is started any more
        }
    }

    /** New camera parameters for the active feed and the views. */
    public void applyCamera(CameraParams p) {
        camera.set(p);
        if (feed != null) feed.setCamera(p);
        // the station's camera is fixed when it is built: rebuild it to solve with the new parameters
        // (for a folder, MJPEG or webcam that means opening the source again: a short reconnect)
        if (simStation != null) useStationSimulator();
        else if (restartLive != null && feed instanceof StationFeed) restartLive.run();
    }

    /** Moves the simulated box (no effect unless the simulator is the source). */
    public void moveBox(BoxPlacement p) {
        placement.set(p);
        if (feed instanceof SimulatedFeed s) s.setBoxPose(p);
        if (simStation != null) simStation.place(toPlacement(p));
    }

    /** Stops the active feed off the FX thread; the device thread ends once it has stopped. */
    @Override
    public void close() {
        stopFeed();
        devices.shutdown();
    }
}

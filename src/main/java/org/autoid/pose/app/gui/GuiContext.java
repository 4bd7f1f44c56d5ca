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
import org.autoid.pose.adapter.camera.FrameSource;
import org.autoid.pose.adapter.camera.FrameSourceException;
import org.autoid.pose.adapter.camera.SimulatedCamera.Placement;
import org.autoid.pose.adapter.camera.WebcamFrameSource;
import org.autoid.pose.app.gui.feed.StationFeed;
import org.autoid.pose.station.BuiltStation;
import org.autoid.pose.adapter.camera.CameraCredentials;
import org.autoid.pose.adapter.camera.GstFrameSource;
import org.autoid.pose.station.CameraChoice;
import org.autoid.pose.station.OnsChoice;
import org.autoid.pose.station.ReaderChoice;
import org.autoid.pose.station.SimulatedStation;
import org.autoid.pose.station.StationBuilder;

import java.io.IOException;
import java.net.URI;
import java.nio.file.Path;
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
    /** The reader and the ONS for the station sources that follow (the devices panel sets them). */
    private volatile ReaderChoice reader = ReaderChoice.simulator();
    private volatile OnsChoice ons = OnsChoice.embedded();
    /** Pause and step (the live view's buttons) for every station source. */
    private final LiveLoop liveLoop = new LiveLoop();
    /** The classroom's faults (docs/teaching.md); the Auto-ID tab listens to {@link #autoIdChanged}. */
    private final javafx.beans.property.LongProperty autoIdChanged = new javafx.beans.property.SimpleLongProperty(this, "autoIdChanged");
    private final ClassroomFaults faults = new ClassroomFaults(() -> autoIdChanged.set(autoIdChanged.get() + 1));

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
    public LiveLoop liveLoop() { return liveLoop; }
    public ClassroomFaults faults() { return faults; }
    /** Counts changes the Auto-ID chain must be shown again for (a fault switched, a new station). */
    public javafx.beans.property.ReadOnlyLongProperty autoIdChangedProperty() { return autoIdChanged; }

    /** The running station, if the source is one (null for the renderer-only feed). */
    public org.autoid.pose.station.Station station() {
        return feed instanceof StationFeed sf ? sf.station() : null;
    }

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
        useStationOn(new CameraChoice.Folder(folder, Math.min(options.fps(), 8), true), () -> useFolder(folder));
    }

    /** The reader for the station sources that follow. */
    public void setReader(ReaderChoice r) { reader = r; }

    /** The ONS for the station sources that follow. */
    public void setOns(OnsChoice o) { ons = o; }

    /** The live station on the simulated rig (simulated camera and reader, the box at the table view's placement). */
    public void useStationSimulator() {
        CameraParams cam = camera.get();
        CameraChoice rig = CameraChoice.simulatedRig(cam.width(), cam.height(), options.fps())
                .placed(SimulatedFeed.FIELD, toPlacement(placement.get()));
        BuiltStation built;
        try {
            // The simulator renders through its own camera (the paper's rig: the "real" camera); poses
            // are solved with the camera settings, as on real hardware, so a calibration shows — and so
            // does a wrong camera.json.
            built = builder(rig, cam).build();
        } catch (IOException | FrameSourceException | RuntimeException e) {
            model.error("station: " + e.getMessage());
            return;
        }
        try {
            SimulatedStation ss = built.simulated().orElseThrow();
            switchTo(new StationFeed(model, built, ss.camera()::truthOf, true, "simulator"), true);
            simStation = ss;
            faults.attach(ss);
        } catch (RuntimeException e) {
            built.close();
            model.error("station: " + e.getMessage());
        }
    }

    // ---- issue 13: a simulated table of several boxes ----

    private final ObjectProperty<org.autoid.pose.core.track.AntennaZones> tableZones =
            new SimpleObjectProperty<>(this, "tableZones", org.autoid.pose.core.track.AntennaZones.NONE);

    private final BooleanProperty tableSource = new SimpleBooleanProperty(this, "tableSource");

    /** Whether the source is the simulated table of several boxes (its boxes follow the script, they are not dragged). */
    public javafx.beans.property.ReadOnlyBooleanProperty tableSourceProperty() { return tableSource; }

    /** The antenna zones of the station on the simulated table (NONE for every other source); the table view draws them. */
    public javafx.beans.property.ReadOnlyObjectProperty<org.autoid.pose.core.track.AntennaZones> tableZonesProperty() { return tableZones; }

    /**
     * The live station on a simulated table of several boxes ({@code station --sim --boxes N}): the
     * table script's boxes, the simulated BRI reader with one antenna per zone, poses solved with the
     * camera settings. The boxes follow the script (they are not dragged).
     */
    public void useStationTable(org.autoid.pose.core.sim.TableScript.Options script, org.autoid.pose.core.track.AntennaZones zones) {
        CameraParams cam = camera.get();
        startTable(new CameraChoice.SimulatedTableRig(cam.width(), cam.height(), options.fps(), null, script, zones), "simulated table");
    }

    private boolean startTable(CameraChoice rig, String label) {
        CameraParams cam = camera.get();
        BuiltStation built;
        try {
            built = new StationBuilder(rig).reader(ReaderChoice.simulator()).ons(ons).cameraParams(cam).frames(liveLoop::gate).build();
        } catch (IOException | FrameSourceException | RuntimeException e) {
            model.error("station: " + e.getMessage());
            return false;
        }
        try {
            var table = built.table().orElseThrow();
            switchTo(new StationFeed(model, built, null, true, label).withBoxTruth(seq -> {
                var ft = table.camera().truthOf(seq);
                return ft == null ? java.util.List.of() : ft.boxes();
            }), true);
            tableZones.set(table.zones());
            tableSource.set(true);
            return true;
        } catch (RuntimeException e) {
            built.close();
            model.error("station: " + e.getMessage());
            return false;
        }
    }

    private final ObjectProperty<org.autoid.pose.station.HandPlacedTable> placedTable = new SimpleObjectProperty<>(this, "placedTable");

    /** The boxes placed by hand when the source is such a table (the table view adds, removes, drags, turns them), else null. */
    public javafx.beans.property.ReadOnlyObjectProperty<org.autoid.pose.station.HandPlacedTable> placedTableProperty() { return placedTable; }

    /**
     * (issue 13, point 7) The live station on a simulated table whose boxes the table view places by
     * hand: added, removed, dragged, turned, each of its own product; the simulated BRI reader with one
     * antenna per zone reads the boxes on the table, the station tracks and binds them as any boxes.
     */
    public void usePlacedTable(org.autoid.pose.station.HandPlacedTable boxes, org.autoid.pose.core.track.AntennaZones zones) {
        CameraParams cam = camera.get();
        CameraChoice rig = new CameraChoice.PlacedTableRig(cam.width(), cam.height(), options.fps(), null, boxes, zones);
        if (startTable(rig, "table placed by hand")) placedTable.set(boxes);
    }

    /**
     * The station on an IP camera (the reader chosen in the devices panel): {@code http(s)://} MJPEG or
     * {@code rtsp(s)://} through GStreamer (TCP); credentials from the URL or the environment. Connecting
     * happens on the station's capture thread.
     */
    public void useMjpeg(String url) {
        URI uri;
        try {
            uri = URI.create(url.trim());
            String scheme = uri.getScheme() == null ? "" : uri.getScheme().toLowerCase(java.util.Locale.ROOT);
            if (!java.util.List.of("http", "https", "rtsp", "rtsps").contains(scheme) || uri.getHost() == null)
                throw new IllegalArgumentException("not an http(s):// or rtsp:// URL");
        } catch (IllegalArgumentException e) {
            // The choice replaces a running stream even when it is refused: a failing stream left
            // running would keep overwriting this message with its own reconnect errors.
            if (feed != null && !simulated.get()) {
                stopFeed();
                model.cameraState("camera: none");
            }
            model.error("camera source: '" + (url.contains("@") ? "…" + url.substring(url.lastIndexOf('@')) : url)
                    + "' is not an MJPEG URL or RTSP URL (" + e.getMessage() + ")");
            return;
        }
        model.error(null);
        model.cameraState("camera: connecting to " + CameraCredentials.withoutUserInfo(uri));
        useStationOn(new CameraChoice.Url(uri, null, GstFrameSource.Transport.TCP), () -> useMjpeg(url));
    }

    /** The station on a GStreamer pipeline (the station's sink appended unless the text names it). */
    public void usePipeline(String pipeline) {
        if (pipeline == null || pipeline.isBlank()) {
            model.error("camera source: type a GStreamer pipeline first, e.g. v4l2src device=/dev/video0 ! jpegdec");
            return;
        }
        model.error(null);
        model.cameraState("camera: starting gstreamer " + pipeline.strip());
        useStationOn(new CameraChoice.Pipeline(pipeline), () -> usePipeline(pipeline));
    }

    /** The station on webcam {@code index}; opening it (and its driver's discovery) runs off the FX thread. */
    public void useWebcam(int index) {
        model.error(null);
        model.cameraState("camera: opening webcam " + index);
        CameraParams cam = camera.get();
        Thread t = new Thread(() -> {
            try {
                FrameSource src = WebcamFrameSource.open(index, cam.width(), cam.height());
                Platform.runLater(() -> useStationOn(owned -> src, () -> useWebcam(index)));
            } catch (Throwable e) {
                model.error("camera source: webcam " + index + ": " + e.getMessage());
                model.cameraState("camera: no webcam");
            }
        }, "gui-webcam-open");
        t.setDaemon(true);
        t.start();
    }

    private void useStationOn(CameraChoice source, Runnable reopen) {
        BuiltStation built;
        try {
            built = builder(source, camera.get()).build();
        } catch (IOException | FrameSourceException e) {
            // A refused source stops a running live source, as for a refused MJPEG URL.
            if (!simulated.get()) stopFeed();
            model.error("camera source: " + e.getMessage());
            model.cameraState("camera: none");
            return;
        } catch (RuntimeException e) {
            model.error("station: " + e.getMessage());
            return;
        }
        try {
            switchTo(new StationFeed(model, built, null, false, null), false);
            restartLive = reopen;
        } catch (RuntimeException e) {
            built.close();
            model.error("station: " + e.getMessage());
        }
    }

    /** Every station of the window is built here: the chosen source, the devices panel's reader and ONS, poses solved with {@code cam}. */
    private StationBuilder builder(CameraChoice source, CameraParams cam) {
        return new StationBuilder(source).reader(reader).ons(ons).cameraParams(cam).frames(liveLoop::gate);
    }

    private static Placement toPlacement(BoxPlacement p) {
        return Placement.at(p.sideUp(), p.x(), p.y(), p.yawDeg());
    }

    private void switchTo(Feed f, boolean sim) {
        stopFeed();
        simStation = null;
        tableZones.set(org.autoid.pose.core.track.AntennaZones.NONE); // issue 13: set again by useStationTable
        tableSource.set(false);
        placedTable.set(null);
        faults.attach(null);
        restartLive = null;
        feed = f;
        simulated.set(sim);
        onDevices(f::start, "starting the source");
        autoIdChanged.set(autoIdChanged.get() + 1);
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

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
import org.autoid.pose.station.CameraChoice;
import org.autoid.pose.station.OnsChoice;
import org.autoid.pose.station.ReaderChoice;
import org.autoid.pose.station.SimulatedStation;
import org.autoid.pose.station.StationBuilder;

import java.io.IOException;
import java.net.URI;
import java.nio.file.Path;

/**
 * The controllers' shared application state (FX thread): the model, the active feed, the camera
 * parameters and the embedded PML's object. Switching the camera source closes the old feed and
 * starts the new one; the model stays.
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
                feed.close();
                feed = null;
                model.cameraState("camera: none");
            }
            model.error("camera source: '" + url + "' is not an MJPEG URL (" + e.getMessage() + ")");
            return;
        }
        model.error(null);
        model.cameraState("camera: connecting to " + uri);
        useStationOn(new CameraChoice.Mjpeg(uri), () -> useMjpeg(url));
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
            if (feed != null && !simulated.get()) {
                feed.close();
                feed = null;
            }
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
        if (feed != null) feed.close();
        simStation = null;
        faults.attach(null);
        restartLive = null;
        feed = f;
        simulated.set(sim);
        f.start();
        autoIdChanged.set(autoIdChanged.get() + 1);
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

    @Override
    public void close() {
        if (feed != null) feed.close();
        feed = null;
    }
}

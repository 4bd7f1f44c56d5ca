package org.autoid.pose.app.gui;

import javafx.beans.property.BooleanProperty;
import javafx.beans.property.ObjectProperty;
import javafx.beans.property.SimpleBooleanProperty;
import javafx.beans.property.SimpleObjectProperty;
import org.autoid.pose.adapter.pml.PmlClient;
import org.autoid.pose.app.gui.feed.Feed;
import org.autoid.pose.app.gui.feed.FolderFeed;
import org.autoid.pose.app.gui.feed.SimulatedFeed;
import org.autoid.pose.app.gui.feed.SimulatedFeed.BoxPlacement;
import org.autoid.pose.app.gui.model.LiveModel;
import org.autoid.pose.core.autoid.ObjectInfo;
import org.autoid.pose.core.geometry.CameraParams;

import java.net.URI;
import java.nio.file.Path;

/**
 * The controllers' shared application state (FX thread): the model, the active feed, the camera
 * parameters and the embedded PML's object. Switching the camera source closes the old feed and
 * starts the new one; the model stays.
 */
public final class GuiContext implements AutoCloseable {
    /** The embedded PML of the paper's box (used until the station brings ONS → PML). */
    public static final String EMBEDDED_PML = "classpath:/autoid/box.pml";

    private final LiveModel model = new LiveModel();
    private final GuiOptions options;
    private final ObjectInfo info;
    private final ObjectProperty<CameraParams> camera = new SimpleObjectProperty<>(this, "camera");
    private final ObjectProperty<BoxPlacement> placement = new SimpleObjectProperty<>(this, "placement");
    private final BooleanProperty simulated = new SimpleBooleanProperty(this, "simulated");
    private Feed feed;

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

    public void useSimulator() {
        SimulatedFeed sim = new SimulatedFeed(model, info, camera.get(), placement.get(), options.fps());
        switchTo(sim, true);
    }

    public void useFolder(Path folder) {
        model.error(null);
        model.cameraState("camera: opening folder " + folder);
        switchTo(new FolderFeed(model, info, camera.get(), folder, Math.min(options.fps(), 8)), false);
    }

    private void switchTo(Feed f, boolean sim) {
        if (feed != null) feed.close();
        feed = f;
        simulated.set(sim);
        f.start();
    }

    /** New camera parameters for the active feed and the views. */
    public void applyCamera(CameraParams p) {
        camera.set(p);
        if (feed != null) feed.setCamera(p);
    }

    /** Moves the simulated box (no effect unless the simulator is the source). */
    public void moveBox(BoxPlacement p) {
        placement.set(p);
        if (feed instanceof SimulatedFeed s) s.setBoxPose(p);
    }

    @Override
    public void close() {
        if (feed != null) feed.close();
        feed = null;
    }
}

package org.autoid.pose.app.gui;

import org.autoid.pose.app.gui.feed.SimulatedFeed.BoxPlacement;
import org.autoid.pose.core.geometry.CameraParams;
import org.autoid.pose.core.geometry.Side;

/** How the window starts: camera, the simulated box's first pose, the feeds' frame rate. */
public record GuiOptions(CameraParams camera, BoxPlacement start, double fps, Themes theme) {
    public static GuiOptions defaults() {
        return new GuiOptions(CameraParams.paperRig(), new BoxPlacement(Side.TOP, 0.05, 0.0, 30), 12, Themes.LIGHT);
    }

    public GuiOptions withStart(BoxPlacement p) { return new GuiOptions(camera, p, fps, theme); }
    public GuiOptions withFps(double f) { return new GuiOptions(camera, start, f, theme); }
}

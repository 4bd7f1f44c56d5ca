package org.autoid.pose.app.gui.feed;

import org.autoid.pose.core.geometry.CameraParams;

/**
 * A source of processed frames running on its own thread and posting to a
 * {@link org.autoid.pose.app.gui.model.FrameSink}: the station ({@link StationFeed}: the simulated rig, a folder
 * of frames, MJPEG, a webcam) or the renderer alone ({@link SimulatedFeed}).
 */
public interface Feed extends AutoCloseable {
    /** Starts the feed's thread; returns at once. */
    void start();

    /** New camera parameters for the frames that follow. */
    void setCamera(CameraParams camera);

    /** Whether this feed renders the scene, so the table view may move the box. */
    default boolean simulated() { return false; }

    /** Stops the thread and waits briefly for it. */
    @Override void close();
}

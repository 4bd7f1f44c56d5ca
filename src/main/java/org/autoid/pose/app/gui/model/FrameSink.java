package org.autoid.pose.app.gui.model;

import org.autoid.pose.core.autoid.ObjectInfo;

import java.util.List;

/**
 * The narrow interface through which any feed (the station on any source, or the renderer alone)
 * drives the window. Every method may be called from any thread, as often as the feed likes: the
 * model coalesces calls into at most one pending FX-thread update, latest value wins.
 */
public interface FrameSink {
    /** A processed frame. */
    void accept(FrameResult result);

    /** The camera's state in words ("camera: simulator 640x480", "camera: streaming — folder samples", ...). */
    void cameraState(String state);

    /** The reader's state in words ("none", "simulated", "connected tcp://..."). */
    void readerState(String state);

    /** EPCs (pure URIs) the reader currently sees in its field. */
    void readerField(List<String> epcs);

    /** The object's Auto-ID data (from ONS → PML, or the embedded PML). */
    void objectInfo(ObjectInfo info);

    /** An error to show in the window; null clears it. */
    void error(String message);
}

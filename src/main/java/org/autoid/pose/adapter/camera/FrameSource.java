package org.autoid.pose.adapter.camera;

/**
 * Where frames come from: a webcam, a folder of images, an MJPEG stream or the renderer.
 * Pull-based: {@link #grab()} blocks until the next frame is due and returns it. A failed grab
 * throws {@link FrameSourceException}; the source stays usable and the next call recovers when
 * it can (reopens the device, reconnects the stream, skips the bad file). Not thread-safe: one
 * thread grabs (the station's capture thread); {@link #close()} may be called from any thread
 * and makes a blocked {@code grab()} return promptly with an exception.
 */
public interface FrameSource extends AutoCloseable {

    /** A short human description, e.g. {@code mjpeg http://127.0.0.1:8080/stream}. */
    String describe();

    /** The next frame; blocks until one is available (sources with a rate pace themselves). */
    Frame grab() throws FrameSourceException, InterruptedException;

    /** Idempotent. */
    @Override
    void close();
}

package org.autoid.pose.adapter.camera;

/**
 * Pause and step for any frame source (the window's classroom controls): while paused,
 * {@link #grab()} waits until {@link #step()} lets exactly one frame through; {@link #resume()}
 * lets them flow again. Nothing is grabbed from the source while paused, so the frame on show
 * is the last one taken and a step is exactly the next one. {@link #close()} wakes a waiting grab.
 */
public final class FrameGate implements FrameSource {
    private final FrameSource source;
    private final Object lock = new Object();
    private boolean paused, closed;
    private int permits;

    public FrameGate(FrameSource source) {
        this.source = source;
    }

    public FrameSource source() { return source; }

    public void pause() {
        synchronized (lock) {
            paused = true;
            permits = 0;
        }
    }

    public void resume() {
        synchronized (lock) {
            paused = false;
            lock.notifyAll();
        }
    }

    /** Lets one more frame through while paused (no effect while running). */
    public void step() {
        synchronized (lock) {
            if (paused) permits++;
            lock.notifyAll();
        }
    }

    public boolean paused() {
        synchronized (lock) {
            return paused;
        }
    }

    @Override
    public String describe() { return source.describe(); }

    @Override
    public Frame grab() throws FrameSourceException, InterruptedException {
        synchronized (lock) {
            while (paused && permits == 0 && !closed) lock.wait();
            if (closed) throw new FrameSourceException(FrameSourceException.Kind.CLOSED, describe() + " is closed");
            if (paused) permits--;
        }
        return source.grab();
    }

    @Override
    public void close() {
        synchronized (lock) {
            closed = true;
            lock.notifyAll();
        }
        source.close();
    }
}

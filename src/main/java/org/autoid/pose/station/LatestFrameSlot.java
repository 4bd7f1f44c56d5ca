package org.autoid.pose.station;

import org.autoid.pose.adapter.camera.Frame;

/**
 * The hand-over between capture and detection: one slot, the newest frame wins. {@link #put}
 * never blocks (capture is never held up by a busy detector); a frame replaced before detection
 * took it is counted as dropped. {@link #take} blocks until a frame is there or the slot closes.
 */
final class LatestFrameSlot {
    private Frame frame;
    private long droppedSinceTake;
    private long droppedTotal;
    private boolean closed;

    /** Returns true when it replaced a frame nobody had taken. */
    synchronized boolean put(Frame f) {
        boolean replaced = frame != null;
        if (replaced) {
            droppedSinceTake++;
            droppedTotal++;
        }
        frame = f;
        notifyAll();
        return replaced;
    }

    record Taken(Frame frame, long droppedBefore) {}

    /** The newest frame, or null once closed and empty. */
    synchronized Taken take() throws InterruptedException {
        while (frame == null && !closed) wait();
        if (frame == null) return null;
        Taken t = new Taken(frame, droppedSinceTake);
        frame = null;
        droppedSinceTake = 0;
        return t;
    }

    /** No more frames: {@link #take} returns what is left, then null. */
    synchronized void close() {
        closed = true;
        notifyAll();
    }

    synchronized long droppedTotal() {
        return droppedTotal;
    }
}

package org.autoid.pose.adapter.camera;

/** Paces a source at a fixed rate: {@link #awaitNext()} sleeps until the next frame is due. */
final class Pacer {
    private final long periodNanos;
    private long next;

    /** @param fps frames per second; 0 or less = as fast as possible */
    Pacer(double fps) {
        this.periodNanos = fps > 0 ? (long) (1e9 / fps) : 0;
    }

    void awaitNext() throws InterruptedException {
        if (periodNanos == 0) return;
        long now = System.nanoTime();
        if (next == 0 || now - next > 4 * periodNanos) next = now; // first frame, or fell far behind: no burst
        long wait = next - now;
        if (wait > 0) Thread.sleep(wait / 1_000_000, (int) (wait % 1_000_000));
        next += periodNanos;
    }
}

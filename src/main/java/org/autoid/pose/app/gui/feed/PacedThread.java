package org.autoid.pose.app.gui.feed;

import java.util.function.BooleanSupplier;

/**
 * The renderer-only feed's loop: one daemon thread that runs a setup once, then a
 * step at most {@code maxFps} times a second, until {@link #close()}.
 */
final class PacedThread {
    private final String name;
    private final long periodNanos;
    private volatile boolean running;
    private Thread thread;

    PacedThread(String name, double maxFps) {
        this.name = name;
        this.periodNanos = (long) (1e9 / maxFps);
    }

    /** Starts the thread unless it runs already; a setup returning false ends it at once. */
    synchronized void start(BooleanSupplier setup, Runnable step) {
        if (thread != null) return;
        running = true;
        thread = new Thread(() -> {
            if (!setup.getAsBoolean()) return;
            while (running) {
                long t0 = System.nanoTime();
                step.run();
                long sleep = periodNanos - (System.nanoTime() - t0);
                if (sleep > 0) {
                    try { Thread.sleep(sleep / 1_000_000, (int) (sleep % 1_000_000)); } catch (InterruptedException e) { break; }
                }
            }
        }, name);
        thread.setDaemon(true);
        thread.start();
    }

    synchronized void close() {
        running = false;
        if (thread != null) {
            thread.interrupt();
            try { thread.join(2000); } catch (InterruptedException e) { Thread.currentThread().interrupt(); }
            thread = null;
        }
    }
}

package org.autoid.pose.app.cli;

/**
 * A JVM shutdown hook for the length of a try block: a command that runs until killed (Ctrl-C)
 * still stops its devices; leaving the block removes the hook again.
 *
 * <pre>try (ShutdownHook h = ShutdownHook.install("station-shutdown", station::stop)) { ... }</pre>
 */
final class ShutdownHook implements AutoCloseable {
    private final Thread hook;

    private ShutdownHook(Thread hook) {
        this.hook = hook;
    }

    static ShutdownHook install(String name, Runnable onShutdown) {
        Thread t = new Thread(onShutdown, name);
        Runtime.getRuntime().addShutdownHook(t);
        return new ShutdownHook(t);
    }

    @Override
    public void close() {
        try {
            Runtime.getRuntime().removeShutdownHook(hook);
        } catch (IllegalStateException ignored) {
            // the JVM is shutting down already: the hook runs
        }
    }
}

package org.autoid.pose.app.gui.calib;

import javafx.application.Platform;
import org.autoid.pose.core.calib.CalibrationException;

import java.util.concurrent.Callable;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.RejectedExecutionException;
import java.util.function.Consumer;

/**
 * The wizard's one background thread: captures (render, detect, identify) and fits run here, one
 * at a time, never on the FX thread; the outcome comes back with {@code Platform.runLater}. A
 * {@link CalibrationException} is a refusal (its message in the wizard's terms); anything else is reported as a
 * failure in one line, never a stack trace in the window.
 */
public final class CalibrationWorker implements AutoCloseable {
    private final ExecutorService thread = Executors.newSingleThreadExecutor(r -> {
        Thread t = new Thread(r, "gui-calibration");
        t.setDaemon(true);
        return t;
    });

    /** Runs {@code job}; then, on the FX thread, {@code done} with its value or {@code failed} with why it failed. */
    public <T> void run(Callable<T> job, Consumer<T> done, Consumer<String> failed) {
        try {
            thread.execute(() -> {
                try {
                    T v = job.call();
                    Platform.runLater(() -> done.accept(v));
                } catch (CalibrationException e) {
                    Platform.runLater(() -> failed.accept(CalibrationTerms.inWindowTerms(e)));
                } catch (Exception | Error e) { // a failed job must still end "busy", or the wizard would hang
                    String msg = e.getClass().getSimpleName() + (e.getMessage() == null ? "" : ": " + e.getMessage());
                    Platform.runLater(() -> failed.accept("failed (" + msg + ")"));
                }
            });
        } catch (RejectedExecutionException e) {
            failed.accept("the wizard is closed");
        }
    }

    @Override
    public void close() { thread.shutdownNow(); }
}

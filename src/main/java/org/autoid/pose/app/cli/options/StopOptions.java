package org.autoid.pose.app.cli.options;

import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;

import java.time.Duration;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;

/** {@code --count N} and {@code --duration D}: when a command that runs until killed stops on its own. */
public final class StopOptions {
    @Spec(Spec.Target.MIXEE) CommandSpec mixee;

    private Integer count;
    private Duration duration;

    @Option(names = "--count", paramLabel = "N", description = "Stop after N (frames for the station, lines for the reader).")
    void count(Integer n) {
        if (n != null && n < 1) throw UsageErrors.of(mixee, "--count must be >= 1, was " + n);
        count = n;
    }

    @Option(names = "--duration", paramLabel = "D", converter = DurationConverter.class,
            description = "Stop after this long (e.g. 10s, 500ms, PT1M; a bare number is milliseconds).")
    void duration(Duration d) {
        if (d != null && (d.isNegative() || d.isZero())) throw UsageErrors.of(mixee, "--duration must be positive, was " + d);
        duration = d;
    }

    /** The count, or null when none was given. */
    public Integer count() {
        return count;
    }

    /** The duration, or null when none was given. */
    public Duration duration() {
        return duration;
    }

    /** True once {@code n} reaches the count (never without one). */
    public boolean reached(long n) {
        return count != null && n >= count;
    }

    /** Waits for {@code done}, at most the duration when one was given. */
    public void await(CountDownLatch done) throws InterruptedException {
        if (duration != null) done.await(duration.toMillis(), TimeUnit.MILLISECONDS);
        else done.await();
    }
}

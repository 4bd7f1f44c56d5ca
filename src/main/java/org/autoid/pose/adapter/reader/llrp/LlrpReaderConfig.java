package org.autoid.pose.adapter.reader.llrp;

import java.time.Duration;
import java.util.List;

/**
 * Settings of an {@link LlrpReader}.
 *
 * @param antennas          the ROSpec's {@code AntennaIDs} (1-based); checked against the reader's
 *                          {@code MaxNumberOfAntennaSupported}
 * @param mode              {@link Mode#CONTINUOUS} or {@link Mode#PERIODIC} inventory
 * @param period            {@link Mode#PERIODIC}: the ROSpec's start period (one inventory round per period)
 * @param responseTimeout   how long to wait for the connection event and each response
 * @param keepalive         the reader's {@code KEEPALIVE} period (SET_READER_CONFIG KeepaliveSpec)
 * @param silenceTimeout    nothing at all from the reader this long (no report, no keepalive) = link lost
 * @param backoffInitial    wait before the first reconnect attempt; doubles per failure
 * @param backoffMax        cap of the back-off
 * @param maxAttempts       reconnect attempts before FAILED; 0 = never give up
 * @param resetToFactoryDefault start every connection with {@code ResetToFactoryDefault}
 * @param maxFrame          longest frame accepted (bytes); longer length fields are malformed
 */
public record LlrpReaderConfig(List<Integer> antennas, Mode mode, Duration period, Duration responseTimeout,
                               Duration keepalive, Duration silenceTimeout, Duration backoffInitial,
                               Duration backoffMax, int maxAttempts, boolean resetToFactoryDefault, int maxFrame) {

    /** How the ROSpec runs (LLRP 1.0.1 §10.2.1). */
    public enum Mode {
        /** Immediate start, no stop trigger; a report for every tag read ({@code Upon_N_Tags} N=1). */
        CONTINUOUS,
        /** Periodic start trigger; one report per round ({@code End_Of_ROSpec}), rounds ended by a ROSpec event. */
        PERIODIC
    }

    public static final int DEFAULT_PORT = 5084;

    public LlrpReaderConfig {
        antennas = List.copyOf(antennas);
        if (antennas.isEmpty()) throw new IllegalArgumentException("at least one antenna");
        for (int a : antennas) if (a < 1 || a > 65535) throw new IllegalArgumentException("antenna 1..65535: " + a);
        if (mode == null) throw new IllegalArgumentException("mode");
        positive(period, "period");
        positive(responseTimeout, "responseTimeout");
        positive(keepalive, "keepalive");
        positive(silenceTimeout, "silenceTimeout");
        if (silenceTimeout.compareTo(keepalive) <= 0) throw new IllegalArgumentException("silenceTimeout must exceed keepalive");
        if (maxAttempts < 0) throw new IllegalArgumentException("maxAttempts >= 0");
        if (maxFrame < LlrpFramer.HEADER_BYTES) throw new IllegalArgumentException("maxFrame");
    }

    private static void positive(Duration d, String name) {
        if (d == null || d.isNegative() || d.isZero()) throw new IllegalArgumentException(name + " > 0");
    }

    /**
     * Antenna 1, continuous, 5 s responses (a factory reset takes a real reader a second or
     * two), keepalive every 1 s, link lost after 5 s of silence, back-off 250 ms doubling to 5 s,
     * retry forever, factory reset on connect, 1 MiB frames.
     */
    public static LlrpReaderConfig defaults() {
        return new LlrpReaderConfig(List.of(1), Mode.CONTINUOUS, Duration.ofMillis(250), Duration.ofSeconds(5),
                Duration.ofSeconds(1), Duration.ofSeconds(5), Duration.ofMillis(250), Duration.ofSeconds(5), 0, true,
                LlrpFramer.DEFAULT_MAX_FRAME);
    }

    public LlrpReaderConfig withAntennas(List<Integer> a) {
        return new LlrpReaderConfig(a, mode, period, responseTimeout, keepalive, silenceTimeout, backoffInitial, backoffMax,
                maxAttempts, resetToFactoryDefault, maxFrame);
    }

    public LlrpReaderConfig withMode(Mode m, Duration p) {
        return new LlrpReaderConfig(antennas, m, p, responseTimeout, keepalive, silenceTimeout, backoffInitial, backoffMax,
                maxAttempts, resetToFactoryDefault, maxFrame);
    }

    public LlrpReaderConfig withResponseTimeout(Duration t) {
        return new LlrpReaderConfig(antennas, mode, period, t, keepalive, silenceTimeout, backoffInitial, backoffMax,
                maxAttempts, resetToFactoryDefault, maxFrame);
    }

    /** The keepalive period and the silence after which the link counts as lost. */
    public LlrpReaderConfig withKeepalive(Duration every, Duration lostAfter) {
        return new LlrpReaderConfig(antennas, mode, period, responseTimeout, every, lostAfter, backoffInitial, backoffMax,
                maxAttempts, resetToFactoryDefault, maxFrame);
    }

    public LlrpReaderConfig withBackoff(Duration initial, Duration max) {
        return new LlrpReaderConfig(antennas, mode, period, responseTimeout, keepalive, silenceTimeout, initial, max,
                maxAttempts, resetToFactoryDefault, maxFrame);
    }

    public LlrpReaderConfig withMaxAttempts(int n) {
        return new LlrpReaderConfig(antennas, mode, period, responseTimeout, keepalive, silenceTimeout, backoffInitial,
                backoffMax, n, resetToFactoryDefault, maxFrame);
    }

    public LlrpReaderConfig withResetToFactoryDefault(boolean on) {
        return new LlrpReaderConfig(antennas, mode, period, responseTimeout, keepalive, silenceTimeout, backoffInitial,
                backoffMax, maxAttempts, on, maxFrame);
    }

    public LlrpReaderConfig withMaxFrame(int bytes) {
        return new LlrpReaderConfig(antennas, mode, period, responseTimeout, keepalive, silenceTimeout, backoffInitial,
                backoffMax, maxAttempts, resetToFactoryDefault, bytes);
    }
}

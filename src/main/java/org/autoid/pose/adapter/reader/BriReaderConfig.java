package org.autoid.pose.adapter.reader;

import java.time.Duration;
import java.util.List;
import java.util.stream.Collectors;

/**
 * Settings of a {@link BriReader}.
 *
 * @param antennas            sent as {@code ATTRIB ANTS=...} on connect
 * @param replyTimeout        how long to wait for a reply's {@code OK>}
 * @param backoffInitial      wait before the first reconnect attempt; doubles per failure
 * @param backoffMax          cap of the back-off
 * @param maxAttempts         reconnect attempts before {@link ConnectionState#FAILED}; 0 = never give up
 * @param eventReports        also start {@code READ ANT,EPCID REPORT=EVENT} on connect so the
 *                            reader sends {@code EVT:TAG} when a tag first enters the field
 */
public record BriReaderConfig(List<Integer> antennas, Duration replyTimeout, Duration backoffInitial,
                              Duration backoffMax, int maxAttempts, boolean eventReports) {

    public BriReaderConfig {
        antennas = List.copyOf(antennas);
        if (antennas.isEmpty()) throw new IllegalArgumentException("at least one antenna");
        for (int a : antennas) if (a < 1 || a > 8) throw new IllegalArgumentException("antenna 1..8: " + a);
        if (replyTimeout.isNegative() || replyTimeout.isZero()) throw new IllegalArgumentException("replyTimeout > 0");
        if (maxAttempts < 0) throw new IllegalArgumentException("maxAttempts >= 0");
    }

    /** Antenna 1, 1 s reply timeout, back-off 250 ms doubling to 5 s, retry forever, no event reports. */
    public static BriReaderConfig defaults() {
        return new BriReaderConfig(List.of(1), Duration.ofSeconds(1), Duration.ofMillis(250),
                Duration.ofSeconds(5), 0, false);
    }

    public BriReaderConfig withAntennas(List<Integer> a) {
        return new BriReaderConfig(a, replyTimeout, backoffInitial, backoffMax, maxAttempts, eventReports);
    }

    public BriReaderConfig withReplyTimeout(Duration t) {
        return new BriReaderConfig(antennas, t, backoffInitial, backoffMax, maxAttempts, eventReports);
    }

    public BriReaderConfig withBackoff(Duration initial, Duration max) {
        return new BriReaderConfig(antennas, replyTimeout, initial, max, maxAttempts, eventReports);
    }

    public BriReaderConfig withMaxAttempts(int n) {
        return new BriReaderConfig(antennas, replyTimeout, backoffInitial, backoffMax, n, eventReports);
    }

    public BriReaderConfig withEventReports(boolean on) {
        return new BriReaderConfig(antennas, replyTimeout, backoffInitial, backoffMax, maxAttempts, on);
    }

    String antsAttribute() {
        return antennas.stream().map(String::valueOf).collect(Collectors.joining(","));
    }
}

package org.autoid.pose.core.site;

import java.util.HashMap;
import java.util.Map;

/**
 * Drops QoS 1 redeliveries: a message is new when its (station, seq) has not been seen. Per
 * station it keeps a floor (every seq at or below it has been seen, or given up on) and a ring
 * of {@link #WINDOW} bits for the seqs above it, so messages re-sent out of order after a
 * reconnect are still told apart, in fixed memory (8 KiB a station). A seq beyond the window
 * moves the floor up. The first seq seen from a station is taken to be at most
 * {@link #START_SLACK} ahead of earlier ones still on their way (an aggregator started during a
 * re-send still takes them).
 */
public final class SeqDedup {
    public static final int WINDOW = 1 << 16;
    public static final int START_SLACK = 1024;

    private static final class Station {
        long floor;
        final long[] ring = new long[WINDOW / 64];
        long duplicates;

        boolean get(long seq) {
            int i = (int) Math.floorMod(seq, (long) WINDOW);
            return (ring[i >>> 6] & (1L << (i & 63))) != 0;
        }

        void set(long seq, boolean v) {
            int i = (int) Math.floorMod(seq, (long) WINDOW);
            if (v) ring[i >>> 6] |= 1L << (i & 63);
            else ring[i >>> 6] &= ~(1L << (i & 63));
        }
    }

    private final Map<String, Station> stations = new HashMap<>();
    private long duplicates;

    /** True the first time (station, seq) is offered. */
    public boolean firstTime(String station, long seq) {
        Station s = stations.get(station);
        if (s == null) {
            s = new Station();
            s.floor = seq - 1 - START_SLACK;
            stations.put(station, s);
        }
        if (seq <= s.floor || s.get(seq) && seq - s.floor <= WINDOW) {
            s.duplicates++;
            duplicates++;
            return false;
        }
        if (seq - s.floor > WINDOW) {
            long newFloor = seq - WINDOW;
            if (newFloor - s.floor >= WINDOW) java.util.Arrays.fill(s.ring, 0);
            else for (long q = s.floor + 1; q <= newFloor; q++) s.set(q, false);
            s.floor = newFloor;
        }
        s.set(seq, true);
        while (s.get(s.floor + 1)) {
            s.set(s.floor + 1, false);
            s.floor++;
        }
        return true;
    }

    public long duplicates() {
        return duplicates;
    }

    public long duplicates(String station) {
        Station s = stations.get(station);
        return s == null ? 0 : s.duplicates;
    }
}

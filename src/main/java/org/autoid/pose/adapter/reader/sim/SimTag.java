package org.autoid.pose.adapter.reader.sim;

import org.autoid.pose.adapter.reader.TagRead;

/**
 * A tag the simulator can see: its EPC, the antenna it is in front of, and when it is in the
 * field (milliseconds since the simulator started; {@code toMs} exclusive).
 */
public record SimTag(String epcHex, int antenna, long fromMs, long toMs) {
    public static final long FOREVER = Long.MAX_VALUE;

    public SimTag {
        epcHex = TagRead.normalize(epcHex);
        if (antenna < 1 || antenna > 8) throw new IllegalArgumentException("antenna 1..8: " + antenna);
        if (fromMs < 0 || toMs <= fromMs) throw new IllegalArgumentException("need 0 <= from < to: " + fromMs + ".." + toMs);
    }

    /** In the field on antenna 1, always. */
    public static SimTag of(String epcHex) {
        return new SimTag(epcHex, 1, 0, FOREVER);
    }

    public static SimTag of(String epcHex, int antenna) {
        return new SimTag(epcHex, antenna, 0, FOREVER);
    }

    public boolean inFieldAt(long nowMs) {
        return nowMs >= fromMs && nowMs < toMs;
    }
}

package org.autoid.pose.core.track;

/**
 * @param arrivalWindowS a tag arrival and a track birth this close in time can be the same box (default 2 s)
 * @param tooCloseM      two bound tracks nearer than this are unbound: their boxes cannot be kept apart
 * @param zoneSettleS    a track must have been in the same zones this long before the read the zone rule uses
 *                       (the read may be one poll old; a box that just crossed into another zone waits)
 * @param readLagS       how long before its reply a read may have taken place: a track counts as covered by a read
 *                       only when it was first seen (or re-acquired) at least this long before the read
 */
public record BinderConfig(double arrivalWindowS, double tooCloseM, double zoneSettleS, double readLagS) {
    public static final BinderConfig DEFAULT = new BinderConfig(2.0, 0.03, 0.3, 0.02);

    /**
     * The station's: its reads are stamped with when they were asked for, not answered (the read lies
     * between), so the lag only has to cover the clocks — a camera's capture time mapped onto the wall
     * clock — not the read itself: 5 ms instead of 20.
     */
    public static final BinderConfig STATION = new BinderConfig(2.0, 0.03, 0.3, 0.005);

    public BinderConfig {
        if (!(arrivalWindowS > 0)) throw new IllegalArgumentException("arrival window must be > 0 s, was " + arrivalWindowS);
        if (!(tooCloseM >= 0)) throw new IllegalArgumentException("too-close distance must be >= 0 m, was " + tooCloseM);
        if (!(readLagS >= 0)) throw new IllegalArgumentException("read lag must be >= 0 s, was " + readLagS);
        if (!(zoneSettleS >= 0)) throw new IllegalArgumentException("zone settle time must be >= 0 s, was " + zoneSettleS);
    }
}

package org.autoid.pose.core.track;

/**
 * The tracker's settings.
 *
 * @param birthSightings  k: sightings before a track is born (confirmed)
 * @param timeoutS        a lost track dies after this long unseen (a hand over a marker for a second keeps its track)
 * @param gateM           the gate around a track's prediction while it is followed frame to frame
 * @param lostSpeedMps    how fast the gate of a lost track grows (the box may have been moved under the hand)
 * @param maxGateM        the largest gate of a lost track
 * @param maxSpeedMps     the motion model's speed limit (a larger measured speed is a mismatch, not a motion)
 * @param followS         a track unseen for longer than this is matched as lost (second pass, unique matches only)
 * @param briefMissS      a lost track unseen no longer than this that takes a marker inside its follow gate ({@code gateM}
 *                        of its prediction or last place) was missed, not lost: it is followed on, not re-acquired (at a low
 *                        frame rate one missed detection spans {@code followS}; a box lifted and another put down within
 *                        25 mm of its place within half a second is not what hands do)
 */
public record TrackerConfig(int birthSightings, double timeoutS, double gateM, double lostSpeedMps, double maxGateM,
                            double maxSpeedMps, double followS, double briefMissS) {
    public static final TrackerConfig DEFAULT = new TrackerConfig(3, 2.0, 0.025, 0.06, 0.08, 0.8, 0.25, 0.5);

    public TrackerConfig {
        if (birthSightings < 1) throw new IllegalArgumentException("birth sightings must be >= 1, was " + birthSightings);
        if (!(timeoutS > 0)) throw new IllegalArgumentException("track timeout must be > 0 s, was " + timeoutS);
        if (!(gateM > 0) || !(maxGateM >= gateM)) throw new IllegalArgumentException("gates must be 0 < gate <= max gate");
        if (!(lostSpeedMps >= 0) || !(maxSpeedMps > 0) || !(followS > 0)) throw new IllegalArgumentException("speeds and follow time must be positive");
        if (!(briefMissS >= 0)) throw new IllegalArgumentException("brief miss time must be >= 0 s, was " + briefMissS);
    }
}

package org.autoid.pose.core.track;

import org.autoid.pose.core.geometry.BoxDimensions;

import java.util.Set;

/**
 * A snapshot of one track after a frame. Position and velocity are the motion model's (metres,
 * m/s, table frame); {@code sighting} is the index of this frame's {@link Sighting} it took, or
 * -1 when it was not seen in this frame. {@code bornAt} is when it was confirmed (NaN while
 * tentative), {@code reacquiredAt} when it last took a sighting after being lost (NaN if never) and
 * {@code lostFrom} when it had been seen last before that.
 */
public record Track(long id, TrackState state, double x, double y, double vx, double vy, int side, double yawDeg,
                    double moduleM, Set<BoxDimensions> fits, double firstSeenAt, double bornAt, double lastSeenAt,
                    double reacquiredAt, double lostFrom, int sighting) {

    public boolean seen() {
        return sighting >= 0;
    }

    public boolean fits(BoxDimensions box) {
        return box != null && fits.contains(box);
    }

    public double distance(double px, double py) {
        return Math.hypot(x - px, y - py);
    }
}

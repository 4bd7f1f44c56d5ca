package org.autoid.pose.core.track;

import org.autoid.pose.core.geometry.BoxDimensions;

import java.util.Objects;
import java.util.Set;

/**
 * One marker seen in one frame, carried onto the table: the up-side marker's centre (x, y) in
 * metres (world frame, geometry.md), the side it names, its yaw and measured module, and the box
 * classes (PML dimensions) whose module it fits. {@code marker} is its index in the frame's
 * detection, so the caller can solve its pose under the EPC the track is bound to.
 */
public record Sighting(double x, double y, int side, double yawDeg, double moduleM, Set<BoxDimensions> fits, int marker) {
    public Sighting {
        Objects.requireNonNull(fits, "fits");
        fits = Set.copyOf(fits);
        if (!Double.isFinite(x) || !Double.isFinite(y)) throw new IllegalArgumentException("sighting position must be finite: " + x + ", " + y);
    }

    public double distance(double px, double py) {
        return Math.hypot(x - px, y - py);
    }
}

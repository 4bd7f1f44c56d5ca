package org.autoid.pose.core.site;

/** Yaw angles in degrees on the circle. */
public final class Angles {
    private Angles() {}

    /** {@code deg} in [0, 360). */
    public static double normalize(double deg) {
        double d = deg % 360;
        if (d < 0) d += 360;
        return d == 360 ? 0 : d;
    }

    /** The smallest turn from {@code a} to {@code b}, in [0, 180]. */
    public static double difference(double a, double b) {
        double d = Math.abs(normalize(a) - normalize(b));
        return d > 180 ? 360 - d : d;
    }
}

package org.autoid.pose.core.sim;

/** A point in distorted (raw) pixel coordinates, continuous, per geometry.md: pixel (i, j) covers [i, i+1) × [j, j+1). */
public record ImagePoint(double u, double v) {
    public boolean inside(int width, int height) { return u >= 0 && v >= 0 && u <= width && v <= height; }
    public double distance(ImagePoint o) { return Math.hypot(u - o.u, v - o.v); }
}

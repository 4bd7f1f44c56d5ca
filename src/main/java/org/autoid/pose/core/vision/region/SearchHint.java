package org.autoid.pose.core.vision.region;

/**
 * Where a marker is expected in the next frame: its centre and how far from it the marker and its
 * quiet zone may reach, in raw image pixels (geometry.md's continuous coordinates).
 */
public record SearchHint(double u, double v, double radiusPx) {
    public SearchHint {
        if (!(radiusPx > 0) || !Double.isFinite(u) || !Double.isFinite(v)) throw new IllegalArgumentException("bad search hint " + u + ", " + v + " r " + radiusPx);
    }
}

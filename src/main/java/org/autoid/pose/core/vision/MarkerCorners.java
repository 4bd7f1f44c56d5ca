package org.autoid.pose.core.vision;

/**
 * The marker's outer rectangle (marker.md: 7u × 3u) and what its four image corners say about it.
 * Corners are (u, v) pairs in the order of marker points (-3.5,-1.5), (3.5,-1.5), (3.5,1.5), (-3.5,1.5).
 */
final class MarkerCorners {
    private MarkerCorners() {}

    /** The outer corners in marker coordinates (modules); do not modify. */
    static final double[] OUTER = {-3.5, -1.5, 3.5, -1.5, 3.5, 1.5, -3.5, 1.5};

    /** Mean module in pixels: long edges / 7 and short edges / 3, averaged. */
    static double modulePx(double[] k) {
        return ((dist(k, 0, 1) + dist(k, 3, 2)) / 14 + (dist(k, 0, 3) + dist(k, 1, 2)) / 6) / 2;
    }

    /** Long edges over short edges (7:3 for a marker seen square on). */
    static double aspect(double[] k) { return (dist(k, 0, 1) + dist(k, 3, 2)) / (dist(k, 0, 3) + dist(k, 1, 2)); }

    /**
     * The crossing of the diagonals 0–2 and 1–3, the image of the marker centre under perspective, into {@code out};
     * null when they are parallel. The arithmetic of {@link EdgeRefiner#intersect} on the two diagonals, without their arrays.
     */
    static double[] centre(double[] k, double[] out) {
        double ax = k[0], ay = k[1], adx = k[4] - k[0], ady = k[5] - k[1];
        double bx = k[2], by = k[3], bdx = k[6] - k[2], bdy = k[7] - k[3];
        double det = adx * -bdy - ady * -bdx;
        if (Math.abs(det) < 1e-9) return null;
        double rx = bx - ax, ry = by - ay;
        double s = (rx * -bdy - ry * -bdx) / det;
        out[0] = ax + s * adx; out[1] = ay + s * ady;
        return out;
    }

    static double dist(double[] k, int i, int j) { return Math.hypot(k[2 * i] - k[2 * j], k[2 * i + 1] - k[2 * j + 1]); }
}

package org.autoid.pose.core.vision;

import org.autoid.pose.core.vision.image.GrayU8;

/** Bilinear gray sampling at continuous pixel coordinates (pixel centres at +0.5, geometry.md). */
final class Bilinear {
    private Bilinear() {}

    /**
     * Whether (x, y) lies where {@link #sample} needs no clamping: its four pixels (x0, y0) … (x0 + 1, y0 + 1)
     * are all in the image. True at both ends of a segment means true along it.
     */
    static boolean unclamped(GrayU8 g, double x, double y) {
        return x >= 0.501 && y >= 0.501 && x < g.width - 0.501 && y < g.height - 0.501; // a hair inside: rounding along the segment
    }

    /** Gray at (x, y), clamped to the image; NaN outside it. */
    static double sample(GrayU8 g, double x, double y) {
        double fx = x - 0.5, fy = y - 0.5;
        if (fx < -0.5 || fy < -0.5 || fx > g.width - 0.5 || fy > g.height - 0.5) return Double.NaN;
        // fx, fy ≥ -0.5 here, so truncating (fx + 1) and subtracting 1 is floor without the call.
        int x0 = (int) (fx + 1) - 1, y0 = (int) (fy + 1) - 1;
        double ax = fx - x0, ay = fy - y0;
        int xa = Math.max(0, x0), xb = Math.min(g.width - 1, x0 + 1);
        int ya = Math.max(0, y0), yb = Math.min(g.height - 1, y0 + 1);
        byte[] d = g.data;
        int r0 = g.offset + ya * g.stride, r1 = g.offset + yb * g.stride;
        double top = (d[r0 + xa] & 0xFF) * (1 - ax) + (d[r0 + xb] & 0xFF) * ax;
        double bot = (d[r1 + xa] & 0xFF) * (1 - ax) + (d[r1 + xb] & 0xFF) * ax;
        return top * (1 - ay) + bot * ay;
    }
}

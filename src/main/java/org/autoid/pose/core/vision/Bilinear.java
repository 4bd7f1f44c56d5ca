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

    /** Added to a {@link #sampleFlagged} value whose taps include a pixel at 255 or 0. */
    static final double CLIPPED = 1000;

    /**
     * As {@link #sample}, plus {@link #CLIPPED} when one of the four pixels read is at 255 or 0 —
     * the clip test from the bytes already loaded, so it costs nothing extra.
     */
    static double sampleFlagged(GrayU8 g, double x, double y) {
        double fx = x - 0.5, fy = y - 0.5;
        if (fx < -0.5 || fy < -0.5 || fx > g.width - 0.5 || fy > g.height - 0.5) return Double.NaN;
        int x0 = (int) Math.floor(fx), y0 = (int) Math.floor(fy);
        double ax = fx - x0, ay = fy - y0;
        int xa = Math.max(0, x0), xb = Math.min(g.width - 1, x0 + 1);
        int ya = Math.max(0, y0), yb = Math.min(g.height - 1, y0 + 1);
        byte[] d = g.data;
        int r0 = g.offset + ya * g.stride, r1 = g.offset + yb * g.stride;
        int p00 = d[r0 + xa] & 0xFF, p01 = d[r0 + xb] & 0xFF, p10 = d[r1 + xa] & 0xFF, p11 = d[r1 + xb] & 0xFF;
        double v = (p00 * (1 - ax) + p01 * ax) * (1 - ay) + (p10 * (1 - ax) + p11 * ax) * ay;
        // (p + 1) & 0xFF is 0 for 255, and p is 0 for 0: one test per pixel for both clips.
        boolean clipped = ((p00 + 1) & 0xFF) == 0 || ((p01 + 1) & 0xFF) == 0 || ((p10 + 1) & 0xFF) == 0 || ((p11 + 1) & 0xFF) == 0
                || p00 == 0 || p01 == 0 || p10 == 0 || p11 == 0;
        return clipped ? v + CLIPPED : v;
    }

    /**
     * Whether the bilinear sample at (x, y) reads a pixel clipped at 255 ({@code high}) or at 0
     * ({@code low}): such a pixel says only that the light was at least (at most) that much, so it
     * is no measure of a level. False outside the image (where {@link #sample} is NaN).
     */
    static boolean clipped(GrayU8 g, double x, double y, boolean high, boolean low) {
        double fx = x - 0.5, fy = y - 0.5;
        if (!(fx >= -0.5 && fy >= -0.5 && fx <= g.width - 0.5 && fy <= g.height - 0.5)) return false;
        int x0 = (int) Math.floor(fx), y0 = (int) Math.floor(fy);
        int xa = Math.max(0, x0), xb = Math.min(g.width - 1, x0 + 1);
        int ya = Math.max(0, y0), yb = Math.min(g.height - 1, y0 + 1);
        byte[] d = g.data;
        int r0 = g.offset + ya * g.stride, r1 = g.offset + yb * g.stride;
        return isClipped(d[r0 + xa], high, low) || isClipped(d[r0 + xb], high, low) || isClipped(d[r1 + xa], high, low) || isClipped(d[r1 + xb], high, low);
    }

    private static boolean isClipped(byte b, boolean high, boolean low) {
        int v = b & 0xFF;
        return (high && v == 255) || (low && v == 0);
    }
}

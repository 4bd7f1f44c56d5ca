package org.autoid.pose.core.vision;

/**
 * The result of pattern isolation (paper §4.3): the 8-connected collections of foreground pixels,
 * as row runs with a label each, and per collection its area, bounding box and raw moment sums
 * (pixel indices; add 0.5 for pixel centres). Arrays are reused between frames and may be longer
 * than {@link #count()} / {@link #runCount()}.
 */
public final class PixelCollections {
    int count, runCount;
    int[] runY = new int[0], runS = new int[0], runE = new int[0], runLabel = new int[0], nextRun = new int[0];
    int[] area = new int[0], minX = new int[0], maxX = new int[0], minY = new int[0], maxY = new int[0], firstRun = new int[0];
    long[] sx = new long[0], sy = new long[0], sxx = new long[0], sxy = new long[0], syy = new long[0];

    public int count() { return count; }
    public int runCount() { return runCount; }
    public int area(int c) { return area[c]; }
    public int minX(int c) { return minX[c]; }
    public int maxX(int c) { return maxX[c]; }
    public int minY(int c) { return minY[c]; }
    public int maxY(int c) { return maxY[c]; }

    /** Centroid x of collection c, in continuous pixel coordinates (pixel centres at +0.5). */
    public double centroidX(int c) { return (double) sx[c] / area[c] + 0.5; }
    public double centroidY(int c) { return (double) sy[c] / area[c] + 0.5; }

    /** Central second moments per pixel: {μxx, μxy, μyy}. */
    public double[] centralMoments(int c) { return centralMoments(c, new double[3]); }

    /** As {@link #centralMoments(int)}, into {@code out} (3 doubles): the detector's own, so a frame allocates none. */
    public double[] centralMoments(int c, double[] out) {
        double n = area[c], mx = (double) sx[c] / n, my = (double) sy[c] / n;
        out[0] = sxx[c] / n - mx * mx; out[1] = sxy[c] / n - mx * my; out[2] = syy[c] / n - my * my;
        return out;
    }

    /** First run of collection c; follow with {@link #nextRun(int)} until -1. */
    public int firstRun(int c) { return firstRun[c]; }
    public int nextRun(int r) { return nextRun[r]; }
    public int runY(int r) { return runY[r]; }
    public int runStart(int r) { return runS[r]; }
    /** Inclusive end column of run r. */
    public int runEnd(int r) { return runE[r]; }
    public int runLabel(int r) { return runLabel[r]; }
}

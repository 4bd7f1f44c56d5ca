package org.autoid.pose.core.vision;

/**
 * A plane projective map (3×3, h22 = 1) fitted exactly to four point pairs. Maps marker
 * coordinates (modules) to image pixels, so cells are read where perspective puts them.
 */
public final class Homography {
    private final double[] h;

    private Homography(double[] h) { this.h = h; }

    /** A homography to be filled by {@link #refit} (the identity until then): one per caller that fits every frame. */
    Homography() { this(new double[] {1, 0, 0, 0, 1, 0, 0, 0, 1}); }

    /** From four source points (x, y pairs) to four destination points; null if degenerate. */
    public static Homography fit(double[] src, double[] dst) { return fit(src, dst, new double[WORK]); }

    /** Length of the work space {@link #fit(double[], double[], double[])} needs. */
    public static final int WORK = 72;

    /** As {@link #fit(double[], double[])}, in the caller's {@code work} ({@link #WORK} doubles, overwritten): a frame's fit allocates only its result. */
    public static Homography fit(double[] src, double[] dst, double[] work) {
        if (!eliminate(src, dst, work)) return null;
        double[] h = new double[9];
        solution(work, h);
        return new Homography(h);
    }

    /** The elimination in {@code work} (the solution is then read by {@link #solution}); false when degenerate. */
    private static boolean eliminate(double[] src, double[] dst, double[] work) {
        // One flat 8×9 augmented matrix, row r at 9r: fewer objects than an array of rows.
        double[] a = work;
        java.util.Arrays.fill(a, 0, WORK, 0);
        for (int i = 0; i < 4; i++) {
            double x = src[2 * i], y = src[2 * i + 1], u = dst[2 * i], v = dst[2 * i + 1];
            int r0 = 18 * i, r1 = r0 + 9;
            a[r0] = x; a[r0 + 1] = y; a[r0 + 2] = 1; a[r0 + 6] = -u * x; a[r0 + 7] = -u * y; a[r0 + 8] = u;
            a[r1 + 3] = x; a[r1 + 4] = y; a[r1 + 5] = 1; a[r1 + 6] = -v * x; a[r1 + 7] = -v * y; a[r1 + 8] = v;
        }
        // Gaussian elimination with partial pivoting on the 8×8 system.
        for (int col = 0; col < 8; col++) {
            int piv = col;
            for (int r = col + 1; r < 8; r++) if (Math.abs(a[9 * r + col]) > Math.abs(a[9 * piv + col])) piv = r;
            if (Math.abs(a[9 * piv + col]) < 1e-12) return false;
            if (piv != col) for (int k = 0; k < 9; k++) { double t = a[9 * col + k]; a[9 * col + k] = a[9 * piv + k]; a[9 * piv + k] = t; }
            double p = a[9 * col + col];
            for (int r = 0; r < 8; r++) {
                if (r == col) continue;
                double f = a[9 * r + col] / p;
                if (f == 0) continue;
                for (int k = col; k < 9; k++) a[9 * r + k] -= f * a[9 * col + k];
            }
        }
        return true;
    }

    /** As {@link #fit(double[], double[], double[])}, into this object (no allocation, issue 16); false (this unchanged or partly) if degenerate. */
    boolean refit(double[] src, double[] dst, double[] work) {
        if (!eliminate(src, dst, work)) return false;
        solution(work, h);
        return true;
    }

    private static void solution(double[] a, double[] h) {
        for (int i = 0; i < 8; i++) h[i] = a[9 * i + 8] / a[9 * i + i];
        h[8] = 1;
    }

    /** Maps (x, y) into {@code out[0..1]}. */
    public void map(double x, double y, double[] out) {
        double w = h[6] * x + h[7] * y + h[8];
        out[0] = (h[0] * x + h[1] * y + h[2]) / w;
        out[1] = (h[3] * x + h[4] * y + h[5]) / w;
    }
}

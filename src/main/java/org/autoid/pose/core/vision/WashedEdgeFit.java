package org.autoid.pose.core.vision;

import org.autoid.pose.core.vision.image.GrayU8;

/**
 * Places an outer edge that glare washed out (issue 12) from the marker's own transitions inside
 * it, once its cells are read. {@link EdgeRefiner} first rebuilds such an edge parallel to its
 * opposite at 7:3 of the clean pair's spacing; seen obliquely the marker's image is not 7:3, and
 * that puts a short edge up to a quarter module off (the largest position errors of the
 * {@code highlight} suite). The read cells say where the print changes colour inside the window
 * (marker.md: cell to cell at x = −2.5 + i, the stop cell against the frame at x = ±2.5, a
 * surround-coloured cell against the frame at y = ±0.5); glare beside the marker adds at most a
 * tenth of the contrast there. The washed edge's two corners slide along the two clean edges
 * that meet it, by one common amount, until the homography of the four corners puts those
 * transitions where the marker has them (1-D Gauss–Newton, outliers beyond 3× the median residual
 * dropped, measured twice). Runs only for a marker read with a rebuilt edge.
 */
final class WashedEdgeFit {
    private final EdgeRefiner probe;
    /** Measured transitions: image point (u, v), the marker coordinate it must have. */
    private final double[] pu = new double[64], pv = new double[64], want = new double[64];
    private final boolean[] use = new boolean[64];
    private final double[] residual = new double[64], sorted = new double[64];
    private final double[] p = new double[2], q = new double[2], work = new double[8];
    // Issue 16 (q16a): the fits' homographies and the returned corners are this object's own (the corners valid until its next fit).
    private final Homography h = new Homography(), inv0 = new Homography(), inv1 = new Homography();
    private final double[] hWork = new double[Homography.WORK], fitted = new double[8];
    private static final double[] ACROSS = {-0.25, 0, 0.25};
    /** Most the fit may move the edge from its 7:3 place (modules): obliquity moves it by up to about 0.3. */
    static final double MAX_SHIFT = 0.6;

    WashedEdgeFit(EdgeRefiner probe) { this.probe = probe; }

    /**
     * @param k      the refined corners in the tentative frame (order of {@link MarkerCorners#OUTER})
     * @param edge   the washed edge, as {@link EdgeRefiner.Result#washedEdge()} (0: y = +1.5, 1: x = +3.5, 2: y = −1.5, 3: x = −3.5)
     * @param colour the five cells in the tentative frame, 1 = the print's colour
     * @return new corners (this object's own array, valid until its next fit), or null when the transitions do not place the edge
     */
    double[] fit(GrayU8 g, double[] k, int edge, int[] colour, boolean light) {
        double[] corners = fitted;
        System.arraycopy(k, 0, corners, 0, 8);
        // Corners that slide (indices into OUTER) and the clean corner each slides away from.
        int a, b, fromA, fromB;
        switch (edge) {
            case 0 -> { a = 2; b = 3; fromA = 1; fromB = 0; }
            case 1 -> { a = 1; b = 2; fromA = 0; fromB = 3; }
            case 2 -> { a = 0; b = 1; fromA = 3; fromB = 2; }
            default -> { a = 0; b = 3; fromA = 1; fromB = 2; }
        }
        boolean alongX = edge % 2 == 1;
        double module = MarkerCorners.modulePx(k);
        double ax = k[2 * a] - k[2 * fromA], ay = k[2 * a + 1] - k[2 * fromA + 1], la = Math.hypot(ax, ay);
        double bx = k[2 * b] - k[2 * fromB], by = k[2 * b + 1] - k[2 * fromB + 1], lb = Math.hypot(bx, by);
        ax /= la; ay /= la; bx /= lb; by /= lb;
        double shift = 0;
        for (int round = 0; round < 2; round++) {
            if (!h.refit(MarkerCorners.OUTER, corners, hWork)) return null;
            int n = measure(g, h, alongX, colour, light, module);
            if (n < 3) return null;
            double s = solve(k, a, b, ax, ay, bx, by, n, alongX, shift);
            if (Double.isNaN(s) || Math.abs(s) > MAX_SHIFT * module) return null;
            shift = s;
            slide(k, corners, a, b, ax, ay, bx, by, shift);
        }
        return corners;
    }

    private static void slide(double[] k, double[] out, int a, int b, double ax, double ay, double bx, double by, double s) {
        if (out != k) System.arraycopy(k, 0, out, 0, 8);
        out[2 * a] = k[2 * a] + s * ax; out[2 * a + 1] = k[2 * a + 1] + s * ay;
        out[2 * b] = k[2 * b] + s * bx; out[2 * b + 1] = k[2 * b + 1] + s * by;
    }

    /** Transitions across x (alongX) or across y, three profiles each; returns how many were measured. */
    private int measure(GrayU8 g, Homography h, boolean alongX, int[] colour, boolean light, double module) {
        int n = 0;
        if (alongX) {
            // x = -2.5 + i between cell i-1 (the frame for i = 0) and cell i (the frame for i = 5).
            for (int i = 0; i <= 5; i++) {
                int left = i == 0 ? 1 : colour[i - 1], right = i == 5 ? 1 : colour[i];
                if (left == right) continue;
                double x = -2.5 + i, dir = left == 1 ? 1 : -1; // normal from the print's colour to the surround's
                for (double y : ACROSS) n = probe(g, h, x, y, dir, 0, module, light, x, n);
            }
        } else {
            // y = ±0.5 along each surround-coloured cell: the frame band beyond it is print-coloured.
            for (int i = 0; i < 5; i++) {
                if (colour[i] == 1) continue;
                for (int side = -1; side <= 1; side += 2)
                    for (double x : ACROSS) n = probe(g, h, -2 + i + x, 0.5 * side, 0, -side, module, light, 0.5 * side, n);
            }
        }
        return n;
    }

    private int probe(GrayU8 g, Homography h, double x, double y, double dx, double dy, double module, boolean light, double target, int n) {
        if (n >= pu.length) return n;
        h.map(x, y, p);
        h.map(x + 0.1 * dx, y + 0.1 * dy, q);
        double nx = q[0] - p[0], ny = q[1] - p[1], l = Math.hypot(nx, ny);
        if (!(l > 0)) return n;
        nx /= l; ny /= l;
        double off = probe.interiorEdge(g, p[0], p[1], nx, ny, module, light, (n * 0.6180339887) % 1.0);
        if (Double.isNaN(off)) return n;
        pu[n] = p[0] + off * nx; pv[n] = p[1] + off * ny; want[n] = target;
        return n + 1;
    }

    /** The common slide (pixels) that best puts the measured transitions at their marker coordinates; NaN if none. */
    private double solve(double[] k, int a, int b, double ax, double ay, double bx, double by, int n, boolean alongX, double s) {
        java.util.Arrays.fill(use, 0, n, true);
        for (int pass = 0; pass < 2; pass++) {
            for (int it = 0; it < 4; it++) {
                double jj = 0, jr = 0;
                slide(k, work, a, b, ax, ay, bx, by, s);
                boolean fit0 = inv0.refit(work, MarkerCorners.OUTER, hWork);
                slide(k, work, a, b, ax, ay, bx, by, s + 0.05);
                boolean fit1 = inv1.refit(work, MarkerCorners.OUTER, hWork);
                if (!fit0 || !fit1) return Double.NaN;
                for (int i = 0; i < n; i++) {
                    if (!use[i]) continue;
                    double e0 = coordinate(inv0, i, alongX) - want[i], e1 = coordinate(inv1, i, alongX) - want[i];
                    double d = (e1 - e0) / 0.05;
                    jj += d * d; jr += d * e0;
                }
                if (!(jj > 0)) return Double.NaN;
                double step = -jr / jj;
                s += step;
                if (Math.abs(step) < 1e-3) break;
            }
            if (pass == 1) break;
            // Drop transitions that disagree (a glare-touched profile): beyond 3× the median residual, at least 0.05 module.
            slide(k, work, a, b, ax, ay, bx, by, s);
            Homography inv = inv0;
            if (!inv.refit(work, MarkerCorners.OUTER, hWork)) return Double.NaN;
            double[] r = residual;
            for (int i = 0; i < n; i++) r[i] = Math.abs(coordinate(inv, i, alongX) - want[i]);
            System.arraycopy(r, 0, sorted, 0, n);
            java.util.Arrays.sort(sorted, 0, n);
            double cut = Math.max(0.05, 3 * sorted[n / 2]);
            int kept = 0;
            for (int i = 0; i < n; i++) { use[i] = r[i] <= cut; if (use[i]) kept++; }
            if (kept < 3) return Double.NaN;
            if (kept == n) break;
        }
        return s;
    }

    private double coordinate(Homography inv, int i, boolean alongX) {
        inv.map(pu[i], pv[i], p);
        return alongX ? p[0] : p[1];
    }
}

package org.autoid.pose.core.vision;

import java.util.Arrays;

/**
 * Total least squares line through edge points with one round of outlier rejection (points farther than
 * max(0.3 px, 3 × the median residual) dropped, then refitted): the line of the edge fit ({@link EdgeRefiner})
 * and of the tracked-frame follower ({@link MarkerFollower}). Keeps its scratch between calls: no allocation.
 */
final class RobustLine {
    private final boolean[] keep;
    private final double[] res, sorted;

    RobustLine(int capacity) {
        keep = new boolean[capacity];
        res = new double[capacity];
        sorted = new double[capacity];
    }

    /** The line through px/py[0..n) into {@code out}: {x0, y0, dx, dy, rms, count kept}; null when degenerate. */
    double[] fit(double[] px, double[] py, int n, double[] out) {
        Arrays.fill(keep, 0, n, true);
        double[] l = tls(px, py, n, out);
        if (l == null) return null;
        for (int i = 0; i < n; i++) res[i] = Math.abs((px[i] - l[0]) * -l[3] + (py[i] - l[1]) * l[2]);
        System.arraycopy(res, 0, sorted, 0, n);
        Arrays.sort(sorted, 0, n);
        double cut = Math.max(0.3, 3 * sorted[n / 2]);
        int kept = 0;
        for (int i = 0; i < n; i++) { keep[i] = res[i] <= cut; if (keep[i]) kept++; }
        if (kept >= 3 && kept < n) l = tls(px, py, n, out);
        return l;
    }

    /** TLS over the points with {@code keep[i]}. */
    private double[] tls(double[] px, double[] py, int n, double[] out) {
        double mx = 0, my = 0;
        int c = 0;
        for (int i = 0; i < n; i++) if (keep[i]) { mx += px[i]; my += py[i]; c++; }
        if (c < 2) return null;
        mx /= c; my /= c;
        double sxx = 0, sxy = 0, syy = 0;
        for (int i = 0; i < n; i++) if (keep[i]) {
            double dx = px[i] - mx, dy = py[i] - my;
            sxx += dx * dx; sxy += dx * dy; syy += dy * dy;
        }
        double ang = 0.5 * Math.atan2(2 * sxy, sxx - syy);
        double dx = Math.cos(ang), dy = Math.sin(ang);
        double ss = 0;
        for (int i = 0; i < n; i++) if (keep[i]) {
            double r = (px[i] - mx) * -dy + (py[i] - my) * dx;
            ss += r * r;
        }
        out[0] = mx; out[1] = my; out[2] = dx; out[3] = dy; out[4] = Math.sqrt(ss / c); out[5] = c;
        return out;
    }
}

package org.autoid.pose.core.vision;

import org.autoid.pose.core.vision.image.GrayU8;

/**
 * The marker's quiet zone (marker.md: at least 1u of the surround colour all round): which of its
 * four sides are clear. Sampled half a module outside the outer rectangle, every half module along
 * each side, through the corners' homography; a side is clear when no sample there is nearer the
 * print's colour than the surround's.
 */
final class QuietZone {
    private QuietZone() {}

    /** Number of clear sides (0–4); corners in the order of {@link MarkerCorners#OUTER}. */
    static int clearSides(GrayU8 g, double[] corners, boolean light, double fgLevel, double bgLevel) {
        return (int) check(g, corners, light, fgLevel, bgLevel)[0];
    }

    /** {number of clear sides, mean grey of the clear sides' samples (NaN if none)}. */
    static double[] check(GrayU8 g, double[] corners, boolean light, double fgLevel, double bgLevel) {
        return check(g, corners, light, fgLevel, bgLevel, new Homography(), new double[Homography.WORK], new double[2], new double[2]);
    }

    /** As {@link #check(GrayU8, double[], boolean, double, double)} in the caller's scratch (issue 16): the answer in {@code out}, returned. */
    static double[] check(GrayU8 g, double[] corners, boolean light, double fgLevel, double bgLevel, Homography h, double[] work,
                          double[] p, double[] out) {
        if (!h.refit(MarkerCorners.OUTER, corners, work)) { out[0] = 0; out[1] = Double.NaN; return out; }
        double sum = 0;
        int n = 0;
        double level = (fgLevel + bgLevel) / 2, sign = light ? 1 : -1;
        int clear = 0;
        for (int side = 0; side < 4; side++) {
            boolean ok = true;
            double sideSum = 0;
            int sideN = 0;
            boolean alongX = side % 2 == 0;
            double fixed = side == 0 ? -2 : side == 1 ? 4 : side == 2 ? 2 : -4;
            double half = alongX ? 3.5 : 1.5;
            for (double t = -half; t <= half + 1e-9 && ok; t += 0.5) {
                if (alongX) h.map(t, fixed, p); else h.map(fixed, t, p);
                double v = Bilinear.sample(g, p[0], p[1]);
                if (Double.isNaN(v) || sign * (v - level) > 0) ok = false;
                sideSum += v; sideN++;
            }
            if (ok) { clear++; sum += sideSum; n += sideN; }
        }
        out[0] = clear; out[1] = n == 0 ? Double.NaN : sum / n;
        return out;
    }
}

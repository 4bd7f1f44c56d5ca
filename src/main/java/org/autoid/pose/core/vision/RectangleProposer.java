package org.autoid.pose.core.vision;

import org.autoid.pose.core.vision.image.GrayU8;

import java.util.ArrayList;
import java.util.List;

/**
 * The detector's second candidate generator: marker rectangles proposed from the gray gradients of
 * a region, without relying on the light bar being one clean collection. Used only where the
 * paper's pipeline found a marker-sized collection but could not make a marker of it (a highlight
 * that joined the light frame, a collection broken by glare).
 *
 * <p>The marker's outer edges and its cell edges all run along two perpendicular directions, while
 * a highlight's soft rim runs every way: the dominant orientation modulo 90° is the peak of a
 * histogram of four times the gradient angle (weighted by magnitude), as in a Hough transform
 * restricted to one direction pair. Gradients along each of the two directions are then projected
 * onto it, one histogram per direction and sign: the marker's outer edges are peaks of dark→light
 * gradients on one side and light→dark on the other, and three clean edges still make peaks when
 * glare washes out part of the fourth. Pairs of peaks whose spacing is 7:3 (± 30 %) become
 * rectangle hypotheses, best first; the caller refines and reads each (EdgeRefiner, SideReader),
 * so a hypothesis that is not a marker costs one failed reading.
 */
final class RectangleProposer {
    private static final int ANGLE_BINS = 180, MAX_PEAKS = 4;
    /** Gradients within this angle of an axis vote for an edge across it. */
    private static final double AXIS_COS = Math.cos(Math.toRadians(15));
    private static final double ASPECT = 7.0 / 3.0, ASPECT_TOL = 0.3;

    private float[] gx = new float[0], gy = new float[0], mag = new float[0];
    private final double[] angleHist = new double[ANGLE_BINS], angleTmp = new double[ANGLE_BINS];
    private double[][] proj = new double[4][0];
    // Issue 16 (q16a): the peaks, hypotheses and bars are this object's own, reused from call to call (the same
    // arithmetic and order as lists sorted stably: the first MAX_PEAKS peaks, the first max hypotheses).
    private double[] smoothed = new double[0];
    private final double[][] peakPos = new double[4][MAX_PEAKS], peakStr = new double[4][MAX_PEAKS];
    private final int[] peakN = new int[4];
    private static final int MAX_HYPS = MAX_PEAKS * MAX_PEAKS * MAX_PEAKS * MAX_PEAKS;
    private final double[] hypScore = new double[MAX_HYPS], hypA = new double[MAX_HYPS], hypB = new double[MAX_HYPS],
            hypLa = new double[MAX_HYPS], hypLb = new double[MAX_HYPS];
    private final int[] hypOrder = new int[MAX_HYPS];
    private final List<FilledBar> out = new ArrayList<>(), bars = new ArrayList<>();

    /**
     * Rectangle hypotheses inside [x0, x1) × [y0, y1), best first, as bars (centre, axis, length,
     * width) for {@link EdgeRefiner}: at most {@code max}. The list and its bars are this proposer's own, valid until its
     * next call.
     *
     * @param light marker lighter than its surround (dark→light gradients point into the marker)
     * @param minModule smallest module accepted, pixels
     */
    List<FilledBar> propose(GrayU8 g, int x0, int y0, int x1, int y1, boolean light, double minModule, int max) {
        x0 = Math.max(1, x0); y0 = Math.max(1, y0); x1 = Math.min(g.width - 1, x1); y1 = Math.min(g.height - 1, y1);
        int w = x1 - x0, h = y1 - y0;
        List<FilledBar> out = this.out;
        out.clear();
        if (w < 8 || h < 8) return out;
        int n = w * h;
        if (gx.length < n) { gx = new float[n]; gy = new float[n]; mag = new float[n]; }
        byte[] d = g.data;
        float most = 0;
        // Sobel gradients over the region.
        for (int y = y0; y < y1; y++) {
            int r0 = g.offset + (y - 1) * g.stride, r1 = r0 + g.stride, r2 = r1 + g.stride, o = (y - y0) * w - x0;
            for (int x = x0; x < x1; x++) {
                int a = d[r0 + x - 1] & 0xFF, b = d[r0 + x] & 0xFF, c = d[r0 + x + 1] & 0xFF;
                int l = d[r1 + x - 1] & 0xFF, r = d[r1 + x + 1] & 0xFF;
                int e = d[r2 + x - 1] & 0xFF, f = d[r2 + x] & 0xFF, k = d[r2 + x + 1] & 0xFF;
                float sx = (c + 2 * r + k) - (a + 2 * l + e), sy = (e + 2 * f + k) - (a + 2 * b + c);
                float m = (float) Math.sqrt(sx * sx + sy * sy);
                gx[o + x] = sx; gy[o + x] = sy; mag[o + x] = m;
                if (m > most) most = m;
            }
        }
        if (most < 40) return out;
        float thr = 0.2f * most;
        // Dominant orientation modulo 90°: histogram of 4·angle.
        java.util.Arrays.fill(angleHist, 0);
        for (int i = 0; i < n; i++) {
            if (mag[i] < thr) continue;
            double a4 = 4 * Math.atan2(gy[i], gx[i]);
            int bin = (int) Math.floor((a4 / (2 * Math.PI) + 2) * ANGLE_BINS) % ANGLE_BINS;
            angleHist[bin] += mag[i];
        }
        for (int i = 0; i < ANGLE_BINS; i++)
            angleTmp[i] = angleHist[(i + ANGLE_BINS - 2) % ANGLE_BINS] + 2 * angleHist[(i + ANGLE_BINS - 1) % ANGLE_BINS] + 3 * angleHist[i]
                    + 2 * angleHist[(i + 1) % ANGLE_BINS] + angleHist[(i + 2) % ANGLE_BINS];
        int best = 0;
        for (int i = 1; i < ANGLE_BINS; i++) if (angleTmp[i] > angleTmp[best]) best = i;
        // Refine: circular mean of the 4·angle vectors within ±6 bins of the peak.
        double sc = 0, ss = 0;
        for (int i = 0; i < n; i++) {
            if (mag[i] < thr) continue;
            double a4 = 4 * Math.atan2(gy[i], gx[i]);
            int bin = (int) Math.floor((a4 / (2 * Math.PI) + 2) * ANGLE_BINS) % ANGLE_BINS;
            int db = Math.abs(bin - best); db = Math.min(db, ANGLE_BINS - db);
            if (db > 6) continue;
            sc += mag[i] * Math.cos(a4); ss += mag[i] * Math.sin(a4);
        }
        double theta = Math.atan2(ss, sc) / 4;
        double ca = Math.cos(theta), sa = Math.sin(theta);
        // Projections: axis A = (ca, sa), axis B = (−sa, ca); coordinates from the region's centre.
        double cx0 = (x0 + x1) / 2.0, cy0 = (y0 + y1) / 2.0;
        int half = (int) Math.ceil(Math.hypot(w, h) / 2) + 2, bins = 2 * half + 1;
        for (int q = 0; q < 4; q++) {
            if (proj[q].length < bins) proj[q] = new double[bins];
            java.util.Arrays.fill(proj[q], 0, bins, 0);
        }
        for (int y = y0; y < y1; y++) {
            double py = y + 0.5 - cy0;
            for (int x = x0; x < x1; x++) {
                int i = (y - y0) * w + x - x0;
                float m = mag[i];
                if (m < thr) continue;
                double px = x + 0.5 - cx0;
                double ua = (gx[i] * ca + gy[i] * sa) / m, ub = (-gx[i] * sa + gy[i] * ca) / m;
                if (Math.abs(ua) >= AXIS_COS) {
                    double a = px * ca + py * sa;
                    vote(proj[ua > 0 ? 0 : 1], a + half, m);
                } else if (Math.abs(ub) >= AXIS_COS) {
                    double b = -px * sa + py * ca;
                    vote(proj[ub > 0 ? 2 : 3], b + half, m);
                }
            }
        }
        // Peaks (position in the projection, strength) for each direction and sign.
        for (int q = 0; q < 4; q++) peakN[q] = peaks(proj[q], bins, peakPos[q], peakStr[q]);
        // Light marker: gradient points inward, so the low edge has +, the high edge −; dark: the reverse.
        int lowA = light ? 0 : 1, highA = light ? 1 : 0, lowB = light ? 2 : 3, highB = light ? 3 : 2;
        int hyps = 0;
        for (int i1 = 0; i1 < peakN[lowA]; i1++) for (int i2 = 0; i2 < peakN[highA]; i2++) {
            double a10 = peakPos[lowA][i1], a11 = peakStr[lowA][i1], a20 = peakPos[highA][i2], a21 = peakStr[highA][i2];
            double la = a20 - a10;
            if (la < 3 * minModule) continue;
            for (int j1 = 0; j1 < peakN[lowB]; j1++) for (int j2 = 0; j2 < peakN[highB]; j2++) {
                double b10 = peakPos[lowB][j1], b11 = peakStr[lowB][j1], b20 = peakPos[highB][j2], b21 = peakStr[highB][j2];
                double lb = b20 - b10;
                if (lb < 3 * minModule) continue;
                double longS = Math.max(la, lb), shortS = Math.min(la, lb);
                if (Math.abs(longS / shortS / ASPECT - 1) > ASPECT_TOL || longS / 7 < minModule) continue;
                // Strength per unit of edge length: a washed-out stretch lowers its edge, not the others.
                double score = (a11 + a21) / lb + (b11 + b21) / la;
                hypScore[hyps] = score; hypA[hyps] = (a10 + a20) / 2 - half; hypB[hyps] = (b10 + b20) / 2 - half; hypLa[hyps] = la; hypLb[hyps] = lb;
                // Best first, ties in the order found (a stable sort): inserted after every score not below its own.
                int k = hyps;
                while (k > 0 && Double.compare(score, hypScore[hypOrder[k - 1]]) > 0) { hypOrder[k] = hypOrder[k - 1]; k--; }
                hypOrder[k] = hyps;
                hyps++;
            }
        }
        for (int o = 0; o < hyps; o++) {
            if (out.size() >= max) break;
            int hy = hypOrder[o];
            double ac = hypA[hy], bc = hypB[hy], la = hypLa[hy], lb = hypLb[hy];
            double cx = cx0 + ac * ca - bc * sa, cy = cy0 + ac * sa + bc * ca;
            boolean alongA = la >= lb;
            double t = alongA ? theta : theta + Math.PI / 2;
            if (t > Math.PI / 2) t -= Math.PI;
            double len = Math.max(la, lb), wid = Math.min(la, lb);
            if (bars.size() == out.size()) bars.add(new FilledBar());
            out.add(bars.get(out.size()).set((int) (len * wid), 0, cx, cy, t, len, wid));
        }
        return out;
    }

    private static void vote(double[] hist, double pos, double weight) {
        int i = (int) Math.floor(pos);
        double f = pos - i;
        if (i >= 0 && i < hist.length) hist[i] += weight * (1 - f);
        if (i + 1 >= 0 && i + 1 < hist.length) hist[i + 1] += weight * f;
    }

    /**
     * Up to {@link #MAX_PEAKS} local maxima of the [1 2 1]-smoothed projection above a fifth of its highest, strongest
     * first (ties in position order), their positions and strengths into {@code pos} and {@code str}; returns how many.
     */
    private int peaks(double[] p, int bins, double[] pos, double[] str) {
        if (smoothed.length < bins) smoothed = new double[bins];
        double[] s = smoothed;
        double top = 0;
        for (int i = 0; i < bins; i++) {
            s[i] = (i > 0 ? p[i - 1] : 0) + 2 * p[i] + (i + 1 < bins ? p[i + 1] : 0);
            top = Math.max(top, s[i]);
        }
        int found = 0;
        for (int i = 1; i + 1 < bins; i++) {
            if (s[i] < 0.2 * top || s[i] < s[i - 1] || s[i] <= s[i + 1]) continue;
            // Sub-bin position from a parabola through the three bins.
            double den = s[i - 1] - 2 * s[i] + s[i + 1];
            double off = den < 0 ? 0.5 * (s[i - 1] - s[i + 1]) / den : 0;
            // Strength: the peak with its neighbours (an edge spreads over about three bins).
            double strength = p[i - 1] + p[i] + p[i + 1];
            // Kept strongest first, ties in position order (a stable sort), at most MAX_PEAKS.
            int k = Math.min(found, MAX_PEAKS);
            while (k > 0 && Double.compare(strength, str[k - 1]) > 0) {
                if (k < MAX_PEAKS) { pos[k] = pos[k - 1]; str[k] = str[k - 1]; }
                k--;
            }
            if (k < MAX_PEAKS) { pos[k] = i + off; str[k] = strength; }
            found++;
        }
        return Math.min(found, MAX_PEAKS);
    }
}

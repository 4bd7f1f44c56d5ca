package org.autoid.pose.core.vision;

import org.autoid.pose.core.vision.image.RgbU8;

import java.util.Arrays;
import java.util.Locale;

/**
 * The tracked frame's fast path (issue 16): a marker seen in the last frame is followed into this
 * one from its corners alone. Short gray profiles are sampled straight from the frame's RGB pixels
 * across each predicted edge (no gray image, no threshold, no labelling), the edge is placed in
 * each profile by the area under its normalised transition (as {@link EdgeRefiner} does), a line
 * is fitted to each edge, the corners are the lines' intersections, and the five cells are read
 * at their centres against the levels the edges measured.
 *
 * <p>It only ever confirms what the last frame showed: the reading must give the track's own five
 * bits (so its side and reading direction), every edge must show the marker's contrast, fit its
 * line tightly and be sharp, the shape must stay 7:3 and the module what it was, and the marker
 * must be within the profiles' reach of the prediction. Anything doubtful — blur wide enough for the
 * blur model, light at clipping, a hand over an edge, a shadow across the cells, a marker near
 * the image's edge — returns null and the caller runs the full search of the region, so what this
 * path cannot vouch for is decided as before. docs/performance.md "Tracked frames: the marker follower".
 *
 * <p>Not thread-safe: one per detection thread; it keeps its work space from frame to frame.
 */
public final class MarkerFollower {
    private static final double ASPECT = 7.0 / 3.0;
    /** Profiles reach this far (modules) each side of the predicted edge: ±0.6 module of window around an edge up to 0.4 module away. */
    static final double REACH_MODULES = 1.0;
    /** How far (modules) an edge may lie from its prediction; the window for its levels and area is ±0.6 module around it. */
    static final double GATE_MODULES = REACH_MODULES - 0.6;
    /** Profiles per module along each edge (two thirds of the full fit's three, in one pass instead of two). */
    private static final double PROFILES_PER_MODULE = 2;
    /** Smallest module followed (640×480 and up at the paper rig: ≈ 9 px): below it the short profiles hold too few samples, and the full search decides. */
    static final double MIN_MODULE_PX = 6;
    /**
     * Blur the follower leaves to the full search: the detector's own threshold for its blur model (the widest edge's
     * mean ramp-equivalent width at least 2.6 px and 0.6 module), so a marker the detector would read by the blur
     * model is never followed instead.
     */
    private static final double BLURRED_EDGE_MODULES = 0.6, BLURRED_EDGE_PX = 2.6;
    /** An edge's line must fit its points this well (RMS, px) with at most a quarter of them dropped as outliers. */
    static final double MAX_RMS_PX = 0.3;
    /** Every cell sample must lie this far (fraction of half the contrast) on its side of the mid level. */
    static final double CELL_MARGIN = 0.3;
    /** Light at or next to clipping: the detector's glare guards decide. */
    private static final int GLARE_LEVEL = 252;
    /** How far the module and the shape may change from the last frame's. */
    static final double MODULE_CHANGE = 0.08, ASPECT_CHANGE = 0.08;
    private static final int WR = 19595, WG = 38470, WB = 7471;

    private final double[] profile = new double[256];
    private final double[] px = new double[64], py = new double[64];
    private final RobustLine robustLine = new RobustLine(64);
    private final double[] inLevels = new double[256], outLevels = new double[256], lv = new double[256];
    private final double[][] lines = new double[4][6];
    private final double[] point = new double[2], map = new double[2];
    private final double[] edgeOut = new double[4], homographyWork = new double[Homography.WORK];
    // Issue 16: the prediction, the corners, the bits, the diagonals and the cells' homography live here from frame to frame.
    private final double[] predicted = new double[8], corners = new double[8];
    private final double[] centrePoint = new double[2];
    private final int[] bits = new int[5];
    private final Homography homography = new Homography();
    private int levelN;
    private double widthMax;
    /** The last failure: a format, its numbers, and a profile's own reason; formatted only when asked for. */
    private String failFmt, failText, profileFailure;
    private final double[] failArg = new double[4];
    private int failArgs;

    /** Why the last {@link #follow} returned null (formatted here, not on the tracked path: a failure allocates nothing). */
    public String lastFailure() {
        if (failFmt == null) return null;
        Object[] args = new Object[failArgs + (failText != null ? 1 : 0)];
        for (int i = 0; i < failArgs; i++) args[i] = failArg[i];
        if (failText != null) args[failArgs] = failText;
        return args.length == 0 ? failFmt : String.format(Locale.ROOT, failFmt, args);
    }

    /**
     * Follows {@code last} (a marker of the last frame, in frame pixels) into {@code frame}, expected
     * displaced by (du, dv) px. Only pixels of [x0, x1) × [y0, y1) are read (the region the caller
     * would search otherwise); a profile that would leave it fails the following.
     *
     * @return the marker in this frame, with {@code last}'s side, bits and polarity; null when doubtful
     */
    public MarkerObservation follow(RgbU8 frame, MarkerObservation last, double du, double dv, int x0, int y0, int x1, int y1) {
        return follow(frame, last, du, dv, 0, x0, y0, x1, y1);
    }

    /**
     * As {@link #follow(RgbU8, MarkerObservation, double, double, int, int, int, int)}, the marker also
     * expected turned by {@code turnRad} about its last centre (radians from +u toward +v: clockwise on
     * screen, the opposite sense of {@link MarkerObservation#angleImgDeg}), then displaced: the caller's
     * prediction of how it turns between frames. Allocates only the marker it returns.
     */
    public MarkerObservation follow(RgbU8 frame, MarkerObservation last, double du, double dv, double turnRad, int x0, int y0, int x1, int y1) {
        failFmt = null;
        double module = last.modulePx();
        if (!(module >= MIN_MODULE_PX)) return fail("module %.1f px too small to follow", module);
        boolean light = last.polarity() == Polarity.LIGHT;
        double[] k = predicted;
        double lu = last.u(), lv = last.v(), cos = Math.cos(turnRad), sin = Math.sin(turnRad);
        for (int i = 0; i < 8; i += 2) {
            double ru = last.corner(i) - lu, rv = last.corner(i + 1) - lv;
            k[i] = turnRad == 0 ? last.corner(i) + du : lu + cos * ru - sin * rv + du;
            k[i + 1] = turnRad == 0 ? last.corner(i + 1) + dv : lv + sin * ru + cos * rv + dv;
        }
        for (int i = 0; i < 5; i++) bits[i] = last.bit(i);
        double cx = (k[0] + k[2] + k[4] + k[6]) / 4, cy = (k[1] + k[3] + k[5] + k[7]) / 4;
        // Bounds for the bilinear's four pixels: sample centres at least half a pixel inside the region.
        double bx0 = x0 + 0.5, by0 = y0 + 0.5, bx1 = x1 - 0.501, by1 = y1 - 0.501;
        double reach = REACH_MODULES * module;
        prefetch(frame, k, reach + 2, x0, y0, x1, y1);
        levelN = 0;
        widthMax = 0;
        double rmsSum = 0;
        int pts = 0;
        // Edge e runs from corner e to corner e+1: y = -1.5, x = +3.5, y = +1.5, x = -3.5 (marker coordinates).
        for (int e = 0; e < 4; e++) {
            double ax = k[2 * e], ay = k[2 * e + 1], bx = k[(2 * e + 2) % 8], by = k[(2 * e + 3) % 8];
            double len = Math.hypot(bx - ax, by - ay);
            if (len < 2) return fail("degenerate prediction");
            double tx = (bx - ax) / len, ty = (by - ay) / len, nx = ty, ny = -tx;
            // Outward: away from the centre.
            if ((ax - cx) * nx + (ay - cy) * ny < 0) { nx = -nx; ny = -ny; }
            // Profiles spread over the edge's middle, 0.8 module clear of the corners (as the full fit's).
            double span = len - 2 * Math.min(0.4 * len, Math.max(0.1 * len, 0.8 * module));
            int n = Math.min(px.length, Math.max(5, (int) Math.round(span / module * PROFILES_PER_MODULE)));
            int got = 0;
            double widthSum = 0;
            for (int i = 0; i < n; i++) {
                double t = (len - span) / 2 + span * (i + 0.5) / n;
                double qx = ax + t * tx, qy = ay + t * ty;
                double sx = qx - (reach + 1.5) * nx, sy = qy - (reach + 1.5) * ny, ex = qx + (reach + 1.5) * nx, ey = qy + (reach + 1.5) * ny;
                if (Math.min(sx, ex) < bx0 || Math.max(sx, ex) > bx1 || Math.min(sy, ey) < by0 || Math.max(sy, ey) > by1)
                    return fail("edge %.0f reaches beyond the region", e);
                if (!edgeAlong(frame, qx, qy, nx, ny, module, reach, light)) return failWith("edge %.0f: %s", e);
                px[got] = qx + edgeOut[0] * nx; py[got] = qy + edgeOut[0] * ny;
                inLevels[levelN] = edgeOut[1]; outLevels[levelN] = edgeOut[2]; levelN++;
                widthSum += edgeOut[3];
                got++;
            }
            widthMax = Math.max(widthMax, widthSum / got);
            double[] line = fitLine(got, lines[e]);
            if (line == null) return fail("edge %.0f: no line", e);
            if (line[5] < 0.75 * got) return fail("edge %.0f: %.0f of %.0f points off its line", e, got - (int) line[5], got);
            if (line[4] > MAX_RMS_PX) return fail("edge %.0f: line residual %.2f px", e, line[4]);
            rmsSum += line[4] * line[4] * line[5];
            pts += (int) line[5];
        }
        // Profiles are single sharp steps of one contrast: a hand, a shadow or a neighbour on an edge is not.
        double fg = median(inLevels), bg = median(outLevels), contrast = light ? fg - bg : bg - fg;
        if (!(contrast >= 20)) return fail("contrast %.0f", contrast);
        for (int i = 0; i < levelN; i++)
            if (Math.abs(inLevels[i] - fg) > 0.25 * contrast || Math.abs(outLevels[i] - bg) > 0.2 * contrast)
                return fail("an edge profile's levels (%.0f / %.0f) stand out from the marker's (%.0f / %.0f)", inLevels[i], outLevels[i], fg, bg);
        if (widthMax >= BLURRED_EDGE_PX && widthMax >= BLURRED_EDGE_MODULES * module) return fail("edges %.1f px wide: blurred", widthMax);
        double[] c = corners;
        for (int i = 0; i < 4; i++) {
            // Corner i: edges i-1 and i.
            double[] p = EdgeRefiner.intersect(lines[(i + 3) % 4], lines[i], point);
            if (p == null) return fail("parallel edges");
            c[2 * i] = p[0]; c[2 * i + 1] = p[1];
        }
        // The prediction turned and moved the last corners rigidly: its aspect is the last frame's.
        double aspect = MarkerCorners.aspect(c), lastAspect = MarkerCorners.aspect(k), newModule = MarkerCorners.modulePx(c);
        if (Math.abs(aspect / lastAspect - 1) > ASPECT_CHANGE || Math.abs(aspect / ASPECT - 1) > 0.22) return fail("aspect %.2f (last %.2f)", aspect, lastAspect);
        if (Math.abs(newModule / module - 1) > MODULE_CHANGE) return fail("module %.2f px (last %.2f)", newModule, module);
        double[] centre = MarkerCorners.centre(c, centrePoint);
        if (centre == null) return fail("diagonals do not cross");
        double predU = lu + du, predV = lv + dv;
        if (Math.hypot(centre[0] - predU, centre[1] - predV) > GATE_MODULES * module) return fail("moved beyond the gate");
        if (!homography.refit(MarkerCorners.OUTER, c, homographyWork)) return fail("degenerate corners");
        double margin = readCells(frame, homography, bits, light, (fg + bg) / 2, contrast, bx0, by0, bx1, by1);
        if (Double.isNaN(margin)) return null;
        double rms = Math.sqrt(rmsSum / Math.max(1, pts));
        double shape = Math.max(0, 1 - Math.abs(aspect / ASPECT - 1) / 0.22);
        // The one allocation of a followed marker: the result (its constructor copies the corners and bits).
        return new MarkerObservation(last.side(), centre[0], centre[1], MarkerDetector.axisAngle(c, centre), c, newModule,
                margin * shape * Math.exp(-rms), last.polarity(), last.threshold(), bits, rms);
    }

    /**
     * The five cells (3×3 samples at ±0.25 module each, as {@link SideReader}) and both ends of the
     * frame band: every sample clearly on one side of the mid level, the cells' bits the track's.
     * Returns the worst cell's mean margin, or NaN with the reason kept for {@link #lastFailure}.
     */
    private double readCells(RgbU8 f, Homography h, int[] bits, boolean light, double mid, double contrast,
                             double bx0, double by0, double bx1, double by1) {
        double sign = light ? 1 : -1, half = contrast / 2, worst = 1;
        for (int i = 0; i < 5; i++) {
            double sum = 0;
            boolean markerColour = bits[i] == 1;
            for (int a = -1; a <= 1; a++)
                for (int b = -1; b <= 1; b++) {
                    h.map(-2 + i + 0.25 * a, 0.25 * b, map);
                    if (map[0] < bx0 || map[0] > bx1 || map[1] < by0 || map[1] > by1) { fail("cell outside the region"); return Double.NaN; }
                    double s = sign * (gray(f, map[0], map[1]) - mid) / half;
                    if (markerColour ? s < CELL_MARGIN : s > -CELL_MARGIN) {
                        fail("cell %.0f does not read the track's bit %.0f clearly (%.2f)", i, bits[i], s);
                        return Double.NaN;
                    }
                    sum += s;
                }
            worst = Math.min(worst, Math.abs(sum / 9));
        }
        for (int end = -1; end <= 1; end += 2) {
            h.map(3.0 * end, 0, map);
            if (map[0] < bx0 || map[0] > bx1 || map[1] < by0 || map[1] > by1) { fail("frame band outside the region"); return Double.NaN; }
            if (sign * (gray(f, map[0], map[1]) - mid) / half < CELL_MARGIN) { fail("frame band broken at an end"); return Double.NaN; }
        }
        return worst;
    }

    /**
     * One profile from (qx, qy) along the outward normal (nx, ny), over ±reach: one sample where the
     * normal crosses each pixel row (or column, whichever it crosses more steeply), interpolated
     * linearly between the two pixels beside the crossing — a fifth of the pixel reads of bilinear
     * samples at half-pixel steps, and where the crossings fall moves from profile to profile along
     * the edge, so the integral's discretisation averages out. The edge is placed at the steepest
     * fall (toward the outside colour) within the gate, then to sub-pixel precision by the area under
     * the normalised profile over ±0.6 module around it. Fills {@link #edgeOut} {offset, inside
     * level, outside level, width}; false with the reason. The caller has checked the pixels are in
     * the region.
     */
    private boolean edgeAlong(RgbU8 f, double qx, double qy, double nx, double ny, double module, double reach, boolean light) {
        double[] s = profile;
        byte[] d8 = f.data;
        int stride = f.stride, off = f.offset;
        double sign = light ? 1 : -1;
        boolean rows = Math.abs(ny) >= Math.abs(nx);
        double major = rows ? ny : nx, minor = rows ? nx : ny, qa = rows ? qy : qx, qb = rows ? qx : qy;
        double step = 1 / Math.abs(major);
        // Pixel centres r + 0.5 along the major axis, in the order of growing d.
        int dir = major > 0 ? 1 : -1;
        int r0 = (int) Math.floor(qa - reach * Math.abs(major) - 0.5) + 1, r1 = (int) Math.floor(qa + reach * Math.abs(major) - 0.5);
        int m = r1 - r0 + 1;
        if (m < 4 || m > s.length) { profileFailure = "profile length"; return false; }
        int first = dir > 0 ? r0 : r1;
        double d0 = (first + 0.5 - qa) / major, slope = minor / major;
        int along = rows ? stride : 3, across = rows ? 3 : stride;
        int max = 0;
        for (int j = 0; j < m; j++) {
            int r = first + dir * j;
            double b = qb + (r + 0.5 - qa) * slope - 0.5;
            int c = (int) b;
            double t = b - c;
            int i = off + r * along + c * across;
            int g0 = gray(d8, i), g1 = gray(d8, i + across);
            max = Math.max(max, Math.max(g0, g1));
            s[j] = sign * (g0 + (g1 - g0) * t);
        }
        if (max >= GLARE_LEVEL) { profileFailure = "light at clipping"; return false; }
        double phase = (d0 + reach) / step;
        // Steepest fall over about a pixel, within the gate.
        int w = 1;
        double gate = GATE_MODULES * module;
        int best = -1;
        double bestFall = 0;
        for (int j = w; j < m - w; j++) {
            double d = -reach + (j + phase) * step;
            if (d < -gate || d > gate) continue;
            double fall = s[j - w] - s[j + w];
            if (fall > bestFall) { bestFall = fall; best = j; }
        }
        if (best < 0) { profileFailure = "no edge"; return false; }
        // Placed twice: from the steepest sample, then from the first placement, so the window is centred on the edge.
        double e = -reach + (best + phase) * step, win = 0.6 * module;
        for (int pass = 0; pass < 2; pass++) {
            int ja = Math.max(0, (int) Math.ceil((e - win + reach) / step - phase)), jb = Math.min(m - 1, (int) Math.floor((e + win + reach) / step - phase));
            // Levels from 0.36 to 0.9 module each side of the edge (the frame band and the quiet zone are a module wide):
            // beyond the area's window, so that small modules have samples for them too.
            double inside = 0, outside = 0;
            int ni = 0, no = 0;
            for (int j = 0; j < m; j++) {
                double d = -reach + (j + phase) * step - e;
                if (d < -0.36 * module && d >= -0.9 * module) { inside += s[j]; ni++; } else if (d > 0.36 * module && d <= 0.9 * module) { outside += s[j]; no++; }
            }
            if (ni == 0 || no == 0) { profileFailure = "profile too short"; return false; }
            inside /= ni; outside /= no;
            if (inside - outside < 12) { profileFailure = "no contrast"; return false; }
            double sum = 0, spread = 0;
            for (int j = ja; j <= jb; j++) {
                double v = Math.max(0, Math.min(1, (s[j] - outside) / (inside - outside)));
                sum += v;
                spread += v * (1 - v);
            }
            // Sample j stands for [d_j − step/2, d_j + step/2): the inside fraction of the window places the edge.
            e = -reach + (ja + phase) * step - 0.5 * step + sum * step;
            if (!(Math.abs(e) <= gate + 0.25 * module)) { profileFailure = "edge beyond the gate"; return false; }
            edgeOut[0] = e;
            edgeOut[1] = sign * inside;
            edgeOut[2] = sign * outside;
            edgeOut[3] = 6 * spread * step;
        }
        return true;
    }

    /** Kept so the JIT keeps {@link #prefetch}'s reads. */
    private int touched;

    /**
     * One read of each cache line of the predicted marker's box (grown by {@code pad}, inside the region) before the
     * profiles: the frame arrives cold from memory, and these independent reads overlap their misses, where the
     * profiles, walking across rows, would meet them one after another (issue 16: the edges' 46 µs became 30–33 µs,
     * this loop included; docs/performance.md).
     */
    private void prefetch(RgbU8 f, double[] k, double pad, int x0, int y0, int x1, int y1) {
        double minX = Math.min(Math.min(k[0], k[2]), Math.min(k[4], k[6])) - pad, maxX = Math.max(Math.max(k[0], k[2]), Math.max(k[4], k[6])) + pad;
        double minY = Math.min(Math.min(k[1], k[3]), Math.min(k[5], k[7])) - pad, maxY = Math.max(Math.max(k[1], k[3]), Math.max(k[5], k[7])) + pad;
        int ax = Math.max(x0, (int) minX), bx = Math.min(x1 - 1, (int) maxX), ay = Math.max(y0, (int) minY), by = Math.min(y1 - 1, (int) maxY);
        if (ax > bx || ay > by) return;
        byte[] d = f.data;
        int t = 0;
        for (int y = ay; y <= by; y++) {
            int i0 = f.offset + y * f.stride + 3 * ax, i1 = f.offset + y * f.stride + 3 * bx + 2;
            for (int i = i0; i < i1; i += 64) t += d[i];
            t += d[i1];
        }
        touched = t;
    }

    /** Bilinear gray (NTSC weights, as {@link GrayConverter}) at (x, y), pixel centres at +0.5; inside the image. */
    private static double gray(RgbU8 f, double x, double y) {
        double fx = x - 0.5, fy = y - 0.5;
        int x0 = (int) fx, y0 = (int) fy, i = f.offset + y0 * f.stride + 3 * x0;
        double ax = fx - x0, ay = fy - y0;
        byte[] d8 = f.data;
        int g00 = gray(d8, i), g01 = gray(d8, i + 3), g10 = gray(d8, i + f.stride), g11 = gray(d8, i + f.stride + 3);
        double top = g00 + (g01 - g00) * ax, bot = g10 + (g11 - g10) * ax;
        return top + (bot - top) * ay;
    }

    private static int gray(byte[] s, int i) {
        return (WR * (s[i] & 0xFF) + WG * (s[i + 1] & 0xFF) + WB * (s[i + 2] & 0xFF) + 32768) >>> 16;
    }

    private double median(double[] v) {
        System.arraycopy(v, 0, lv, 0, levelN);
        Arrays.sort(lv, 0, levelN);
        return levelN % 2 == 1 ? lv[levelN / 2] : 0.5 * (lv[levelN / 2 - 1] + lv[levelN / 2]);
    }

    /** The edge fit's robust TLS line ({@link RobustLine}) through px/py[0..n): {x0, y0, dx, dy, rms, count}; null below 3 points. */
    private double[] fitLine(int n, double[] out) {
        return n < 3 ? null : robustLine.fit(px, py, n, out);
    }

    /** Keeps the reason's format and numbers; {@link #lastFailure} formats them (no varargs, no boxing here). */
    private MarkerObservation fail(String fmt) { return fail(fmt, 0, 0, 0, 0, 0); }

    private MarkerObservation fail(String fmt, double a) { return fail(fmt, 1, a, 0, 0, 0); }

    private MarkerObservation fail(String fmt, double a, double b) { return fail(fmt, 2, a, b, 0, 0); }

    private MarkerObservation fail(String fmt, double a, double b, double c) { return fail(fmt, 3, a, b, c, 0); }

    private MarkerObservation fail(String fmt, double a, double b, double c, double d) { return fail(fmt, 4, a, b, c, d); }

    private MarkerObservation fail(String fmt, int n, double a, double b, double c, double d) {
        failFmt = fmt;
        failText = null;
        failArgs = n;
        failArg[0] = a; failArg[1] = b; failArg[2] = c; failArg[3] = d;
        return null;
    }

    /** A reason with {@link #edgeAlong}'s own (a constant string) at its end. */
    private MarkerObservation failWith(String fmt, double a) {
        String text = profileFailure;
        fail(fmt, a);
        failText = text;
        return null;
    }
}

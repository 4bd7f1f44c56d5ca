package org.autoid.pose.core.vision;

import org.autoid.pose.core.vision.image.GrayU8;

import java.util.Arrays;

/**
 * Sub-pixel refinement of the marker's outer rectangle on the gray image. The moments of the
 * filled bar give the angle to the pixel grid's resolution only; here each of the four edges is
 * located along many normals by the area under the normalised gray profile (unbiased for any
 * symmetric blur, and it averages noise), a line is fitted to each edge by total least squares
 * with one round of outlier rejection, and the corners are the lines' intersections. Under
 * perspective the diagonals' intersection is exactly the image of the marker centre.
 */
public final class EdgeRefiner {
    /**
     * Refined outer rectangle; corners in the tentative frame (axis = bar's θ). {@code washedEdge}: the
     * edge glare washed out and that was rebuilt from the other three (0: y = +1.5, 1: x = +3.5,
     * 2: y = −1.5, 3: x = −3.5), or −1.
     */
    public static final class Result {
        final double[] corners = new double[8], edgeWidthPx = new double[4];
        double fgLevel, bgLevel, rmsPx;
        int points, washedEdge;

        public double[] corners() { return corners; }
        public double fgLevel() { return fgLevel; }
        public double bgLevel() { return bgLevel; }
        public double rmsPx() { return rmsPx; }
        public int points() { return points; }
        public double[] edgeWidthPx() { return edgeWidthPx; }
        public int washedEdge() { return washedEdge; }

        /** The widest of the four edges' mean transition widths (pixels): how far blur spreads an edge. */
        public double maxEdgeWidthPx() { return Math.max(Math.max(edgeWidthPx[0], edgeWidthPx[1]), Math.max(edgeWidthPx[2], edgeWidthPx[3])); }

        private Result copy() {
            Result r = new Result();
            System.arraycopy(corners, 0, r.corners, 0, 8);
            System.arraycopy(edgeWidthPx, 0, r.edgeWidthPx, 0, 4);
            r.fgLevel = fgLevel; r.bgLevel = bgLevel; r.rmsPx = rmsPx; r.points = points; r.washedEdge = washedEdge;
            return r;
        }
    }

    /**
     * The refiner's own result (issue 16): what {@link #refineScratch} and {@link #refineFromCoarseScratch} return, valid
     * until this refiner's next refinement. The public methods hand out a copy, which never changes.
     */
    private final Result own = new Result();

    private final double[] px = new double[256], py = new double[256], edge = new double[5];
    /** Profiles that read a clipped pixel (255 or 0): kept aside, used only if an edge has too few others. */
    private final double[] cpx = new double[256], cpy = new double[256], cLevels = new double[3 * 256];
    private boolean guards;

    /** Where the surround is checked beyond the window, in modules from the edge. */
    private static final double[] FAR = {0.8, 1.0};
    /** How far (fraction of the contrast) the surround there may differ from the window's outside level. */
    private static final double DISTURBED = 0.07;

    /** Per profile of the current edge: inside level, outside level, transition width. */
    private final double[] pl = new double[3 * 256], lv = new double[256];

    /**
     * Drops the profiles of one edge whose levels stand out from the edge's medians (outside by more
     * than 15 % of the contrast, inside by 25 %): the halo of a highlight lifts the surround by a
     * slope the area under the profile takes for edge. Shading across a marker moves the levels by
     * far less; if fewer than half remain, all are kept.
     */
    private int keepConsistentLevels(int n) {
        if (n < 6) return n;
        double fg = median(0, n), bg = median(1, n), c = Math.abs(fg - bg);
        int k = 0;
        for (int i = 0; i < n; i++) if (Math.abs(pl[3 * i + 1] - bg) <= 0.15 * c && Math.abs(pl[3 * i] - fg) <= 0.25 * c) k++;
        if (k < Math.max(3, n / 2) || k == n) return n;
        int j = 0;
        for (int i = 0; i < n; i++) {
            if (Math.abs(pl[3 * i + 1] - bg) > 0.15 * c || Math.abs(pl[3 * i] - fg) > 0.25 * c) continue;
            px[j] = px[i]; py[j] = py[i]; pl[3 * j] = pl[3 * i]; pl[3 * j + 1] = pl[3 * i + 1]; pl[3 * j + 2] = pl[3 * i + 2];
            j++;
        }
        return j;
    }

    private double median(int field, int n) {
        for (int i = 0; i < n; i++) lv[i] = pl[3 * i + field];
        Arrays.sort(lv, 0, n);
        return n % 2 == 1 ? lv[n / 2] : 0.5 * (lv[n / 2 - 1] + lv[n / 2]);
    }
    private double[] profile = new double[64];
    // Reused between calls so a refinement allocates only its result.
    private final RobustLine robustLine = new RobustLine(256);
    private final double[][] lines = new double[4][6];
    /** Per edge: most of its profiles saw glare (issue 12); cleared each call. */
    private final boolean[] washed = new boolean[4];
    /** Per edge: no profile had contrast left (glare saturated the print and its surround alike); cleared each call. */
    private final boolean[] lost = new boolean[4];
    private final double[] point = new double[2];
    private static final int[][] CORNER_EDGES = {{3, 2}, {1, 2}, {1, 0}, {3, 0}};
    /** The first pass's corners when the second pass is laid out from them ({@link #refineFromCoarse}). */
    private final double[][] seat = new double[4][2];

    /** Samples of a profile are this many times the usual step apart (2 in the sparse first pass of {@link #refineFromCoarse}). */
    private double sampleStep = 1;

    private static double dist(double[] a, double[] b) { return Math.hypot(a[0] - b[0], a[1] - b[1]); }

    /**
     * @param light true when the marker is lighter than its surround
     * @return null when fewer than three good points remain on any edge (with glare guards: on any
     *         edge but one washed-out edge, which is then rebuilt)
     */
    public Result refine(GrayU8 g, FilledBar bar, boolean light) { return refine(g, bar, light, false); }

    /**
     * As {@link #refine(GrayU8, FilledBar, boolean)}; with {@code glareGuards} (the frame shows light
     * at clipping) profiles that read clipped pixels or a lifted surround are set aside, levels that
     * stand out are dropped, and one washed-out edge is rebuilt from the other three. Without glare
     * in view none of this runs, so clean frames cost what they did.
     */
    public Result refine(GrayU8 g, FilledBar bar, boolean light, boolean glareGuards) { return copy(refine(g, bar, light, glareGuards, false)); }

    /**
     * As {@link #refine(GrayU8, FilledBar, boolean, boolean)} from a coarse level's bar (issue 16): a
     * bar of two coarse pixels a module has its angle and extent only roughly, and the second pass
     * lays its profiles out from the bar (their direction and span), so a rough bar moves the result.
     * Here the second pass is laid out from the first pass's own rectangle (its lines' corners) instead:
     * what a full-resolution bar would have given, without measuring one.
     */
    public Result refineFromCoarse(GrayU8 g, FilledBar bar, boolean light, boolean glareGuards) { return copy(refine(g, bar, light, glareGuards, true)); }

    /** As {@link #refine(GrayU8, FilledBar, boolean, boolean)}, into the refiner's own result: valid until its next refinement. */
    Result refineScratch(GrayU8 g, FilledBar bar, boolean light, boolean glareGuards) { return refine(g, bar, light, glareGuards, false); }

    /** As {@link #refineFromCoarse}, into the refiner's own result: valid until its next refinement. */
    Result refineFromCoarseScratch(GrayU8 g, FilledBar bar, boolean light, boolean glareGuards) { return refine(g, bar, light, glareGuards, true); }

    private static Result copy(Result r) { return r == null ? null : r.copy(); }

    private Result refine(GrayU8 g, FilledBar bar, boolean light, boolean glareGuards, boolean reseat) {
        guards = glareGuards;
        double ca = Math.cos(bar.theta()), sa = Math.sin(bar.theta());
        double cx = bar.cx(), cy = bar.cy(), hl = bar.length() / 2, hw = bar.width() / 2;
        double module = bar.length() / 7;
        // Edge k: centre offset along its normal, normal (nx, ny), tangent (tx, ty), half extent.
        java.util.Arrays.fill(washed, false);
        java.util.Arrays.fill(lost, false);
        double fgSum = 0, bgSum = 0, rmsSum = 0;
        double[] widths = own.edgeWidthPx;
        java.util.Arrays.fill(widths, 0);
        int levelN = 0, pts = 0;
        for (int pass = 0; pass < 2; pass++) {
            if (pass == 1 && reseat && !(lost[0] || lost[1] || lost[2] || lost[3])) {
                // The first pass's rectangle: centre, axis and extents for the second pass's layout.
                double sx = 0, sy = 0;
                for (int i = 0; i < 4; i++) {
                    double[] p = intersect(lines[CORNER_EDGES[i][0]], lines[CORNER_EDGES[i][1]], seat[i]);
                    if (p == null) return null;
                    sx += p[0]; sy += p[1];
                }
                double ax = 0, ay = 0;
                for (int k = 0; k <= 2; k += 2) {
                    double[] l = lines[k];
                    double sign = l[2] * ca + l[3] * sa >= 0 ? 1 : -1;
                    ax += sign * l[2]; ay += sign * l[3];
                }
                double an = Math.hypot(ax, ay);
                if (an > 0) { ca = ax / an; sa = ay / an; }
                cx = sx / 4; cy = sy / 4;
                hl = (dist(seat[0], seat[1]) + dist(seat[3], seat[2])) / 4;
                hw = (dist(seat[0], seat[3]) + dist(seat[1], seat[2])) / 4;
                module = 2 * hl / 7;
            }
            fgSum = 0; bgSum = 0; rmsSum = 0; levelN = 0; pts = 0;
            for (int k = 0; k < 4; k++) {
                double nx, ny, dist, half;
                switch (k) {
                    case 0 -> { nx = sa; ny = -ca; dist = hw; half = hl; }   // marker y = +1.5 edge (normal = -b)
                    case 1 -> { nx = ca; ny = sa; dist = hl; half = hw; }    // marker x = +3.5 edge
                    case 2 -> { nx = -sa; ny = ca; dist = hw; half = hl; }   // marker y = -1.5 edge
                    default -> { nx = -ca; ny = -sa; dist = hl; half = hw; } // marker x = -3.5 edge
                }
                double tx = -ny, ty = nx;
                double ox, oy;
                if (pass == 1 && !lost[k]) {
                    // Second pass: centre the profiles on the first pass's line.
                    double[] l = lines[k];
                    double t = (cx - l[0]) * l[2] + (cy - l[1]) * l[3];
                    ox = l[0] + t * l[2]; oy = l[1] + t * l[3];
                    double s = (ox - cx) * nx + (oy - cy) * ny;
                    dist = s;
                } else { ox = cx + dist * nx; oy = cy + dist * ny; }
                // About three profiles per module along the edge: more adds time, not accuracy.
                // From a coarse bar the first pass only places the lines the second is centred on: half the profiles, half the samples.
                boolean sparse = reseat && pass == 0;
                int n = (int) Math.max(6, Math.min(px.length, Math.round(2 * half * 0.8 * (sparse ? 1.5 : 3) / module)));
                sampleStep = sparse ? 2 : 1;
                int got = 0, clipped = 0;
                double widthSum = 0;
                double span = 0.8 * half - 0.5 * module;
                if (span <= 0) span = 0.5 * half;
                for (int i = 0; i < n; i++) {
                    double t = -span + 2 * span * (i + 0.5) / n;
                    double bx = ox + t * tx, by = oy + t * ty;
                    double[] e = edgeAlong(g, bx, by, nx, ny, module, light, (i * 0.6180339887) % 1.0, edge);
                    if (e == null) continue;
                    if (guards && e[4] != 0) {
                        // A clipped pixel in the window (glare at 255, or 0) bends the profile's area:
                        // set aside, so saturation does not pull the edge.
                        cpx[clipped] = bx + e[0] * nx; cpy[clipped] = by + e[0] * ny;
                        cLevels[3 * clipped] = e[1]; cLevels[3 * clipped + 1] = e[2]; cLevels[3 * clipped + 2] = e[3];
                        clipped++;
                        continue;
                    }
                    px[got] = bx + e[0] * nx; py[got] = by + e[0] * ny;
                    pl[3 * got] = e[1]; pl[3 * got + 1] = e[2]; pl[3 * got + 2] = e[3];
                    got++;
                }
                // Washed out: most of this edge's profiles saw glare (clipped, or a lifted surround).
                washed[k] = clipped > got;
                if (guards) got = keepConsistentLevels(got);
                for (int i = 0; i < got; i++) { fgSum += pl[3 * i]; bgSum += pl[3 * i + 1]; levelN++; widthSum += pl[3 * i + 2]; }
                // An edge seen only through clipped pixels (an overexposed print): they are all there is.
                if (got < 3)
                    for (int i = 0; i < clipped; i++) {
                        px[got] = cpx[i]; py[got] = cpy[i];
                        fgSum += cLevels[3 * i]; bgSum += cLevels[3 * i + 1]; levelN++;
                        widthSum += cLevels[3 * i + 2];
                        got++;
                    }
                if (got < 3) {
                    // With glare in view one edge may be saturated through and through (print and
                    // surround both at 255): it is washed out, and rebuilt from the other three below.
                    if (!guards) return null;
                    lost[k] = true;
                    washed[k] = true;
                    continue;
                }
                lost[k] = false;
                widths[k] = widthSum / got;
                double[] line = fitLine(got, lines[k]);
                if (line == null) return null;
                rmsSum += line[4] * line[4] * line[5];
                pts += (int) line[5];
            }
        }
        sampleStep = 1;
        int rebuilt = guards ? rebuildWashedEdge(lines, washed, cx, cy) : -1;
        for (int k = 0; k < 4; k++) if (lost[k] && rebuilt != k) return null;
        // A rebuilt edge's profiles saw glare, not blur: its width says nothing about how blurred the marker is.
        if (rebuilt >= 0) widths[rebuilt] = (widths[0] + widths[1] + widths[2] + widths[3] - widths[rebuilt]) / 3;
        double[] corners = own.corners;
        // Corner order: marker (-3.5,-1.5), (3.5,-1.5), (3.5,1.5), (-3.5,1.5).
        for (int i = 0; i < 4; i++) {
            double[] p = intersect(lines[CORNER_EDGES[i][0]], lines[CORNER_EDGES[i][1]], point);
            if (p == null) return null;
            corners[2 * i] = p[0]; corners[2 * i + 1] = p[1];
        }
        own.fgLevel = fgSum / levelN; own.bgLevel = bgSum / levelN; own.rmsPx = Math.sqrt(rmsSum / Math.max(1, pts));
        own.points = pts; own.washedEdge = rebuilt;
        return own;
    }

    /**
     * Glare that washes out one whole edge leaves three clean ones (issue 12): the washed edge is
     * put where the marker's 7:3 shape puts it, parallel to its opposite edge at 3/7 (long edges)
     * or 7/3 (short edges) of the clean pair's spacing. Perspective changes that ratio by a few
     * per cent at the rig's tilt, far less than the pull of the glare on the edge itself.
     */
    private static int rebuildWashedEdge(double[][] lines, boolean[] washed, double cx, double cy) {
        int k = -1, n = 0;
        for (int i = 0; i < 4; i++) if (washed[i]) { k = i; n++; }
        if (n != 1) return -1;
        double[] opp = lines[(k + 2) % 4], a = lines[(k + 1) % 4], b = lines[(k + 3) % 4];
        // Spacing of the clean perpendicular pair, along the normal of one of them.
        double ax = -a[3], ay = a[2];
        double spacing = Math.abs((b[0] - a[0]) * ax + (b[1] - a[1]) * ay);
        double d = (k % 2 == 0 ? 3.0 / 7.0 : 7.0 / 3.0) * spacing;
        double nx = -opp[3], ny = opp[2];
        if ((cx - opp[0]) * nx + (cy - opp[1]) * ny < 0) { nx = -nx; ny = -ny; }
        // In place (the refiner's own line; the other three are read above): no array a frame.
        double[] l = lines[k];
        l[0] = opp[0] + d * nx; l[1] = opp[1] + d * ny; l[2] = opp[2]; l[3] = opp[3]; l[4] = opp[4]; l[5] = opp[5];
        return k;
    }

    /**
     * Edge offset along the normal from (bx, by): samples the profile over ±0.6 module, takes the
     * inside (marker) and outside (quiet zone) levels at its ends and integrates the normalised
     * profile. Returns {offset, fgLevel, bgLevel, width, 1 if disturbed else 0} or null when the
     * contrast is too low; disturbed: a sample read a clipped pixel, or the surround a module out
     * is not at the outside level.
     */
    private double[] edgeAlong(GrayU8 g, double bx, double by, double nx, double ny, double module, boolean light, double phase, double[] out) {
        double reach = 0.6 * module, step = sampleStep * Math.max(0.1, Math.min(0.25, module / 20));
        int m = (int) Math.ceil(2 * reach / step);
        // Sample positions -reach + (j + phase)·step: the phase differs from profile to profile, so the
        // discretisation error of the integral averages out along the edge instead of biasing it.
        if (profile.length < m) profile = new double[m];
        double[] s = profile;
        double inside = 0, outside = 0;
        int ni = 0, no = 0;
        boolean clipped = false;
        // The whole profile inside the image and no glare guards (the usual case): bilinear without
        // clamping, NaN or clip checks, the same values as Bilinear.sample there.
        double d0 = -reach + phase * step, d1 = -reach + (m - 1 + phase) * step;
        boolean within = !guards && Bilinear.unclamped(g, bx + d0 * nx, by + d0 * ny) && Bilinear.unclamped(g, bx + d1 * nx, by + d1 * ny);
        byte[] px8 = g.data;
        int stride = g.stride, off = g.offset;
        for (int j = 0; j < m; j++) {
            double d = -reach + (j + phase) * step;
            double v;
            if (within) {
                double fx = bx + d * nx - 0.5, fy = by + d * ny - 0.5;
                int x0 = (int) fx, y0 = (int) fy, i = off + y0 * stride + x0;
                double ax = fx - x0, ay = fy - y0;
                double top = (px8[i] & 0xFF) * (1 - ax) + (px8[i + 1] & 0xFF) * ax;
                double bot = (px8[i + stride] & 0xFF) * (1 - ax) + (px8[i + stride + 1] & 0xFF) * ax;
                v = top * (1 - ay) + bot * ay;
            } else {
                v = guards ? Bilinear.sampleFlagged(g, bx + d * nx, by + d * ny) : Bilinear.sample(g, bx + d * nx, by + d * ny);
                if (Double.isNaN(v)) return null;
                if (v >= Bilinear.CLIPPED) { v -= Bilinear.CLIPPED; clipped = true; }
            }
            s[j] = v;
            // Levels from the outer 40 % of the window on each side.
            if (d < -0.6 * reach) { inside += v; ni++; } else if (d > 0.6 * reach) { outside += v; no++; }
        }
        if (ni == 0 || no == 0) return null;
        inside /= ni; outside /= no;
        double contrast = light ? inside - outside : outside - inside;
        if (contrast < 12) return null;
        // Farther out on the quiet zone (0.8 and 1 module) the surround must stay at its level: where
        // it does not, a highlight's halo (or another edge) slopes through the window and would move
        // the edge. Such a profile is marked like a clipped one.
        double far = 0;
        if (guards && !interior) for (double d : FAR) {
            double v = Bilinear.sampleFlagged(g, bx + d * module * nx, by + d * module * ny);
            if (Double.isNaN(v)) { far = Double.NaN; break; }
            if (v >= Bilinear.CLIPPED) { v -= Bilinear.CLIPPED; clipped = true; }
            far += v / FAR.length;
        }
        if (guards && !interior && !(Math.abs(far - outside) <= DISTURBED * contrast)) clipped = true;
        double sum = 0, spread = 0;
        for (int j = 0; j < m; j++) {
            double f = Math.max(0, Math.min(1, (s[j] - outside) / (inside - outside)));
            sum += f;
            spread += f * (1 - f);
        }
        // The inside fraction of the window places the edge.
        // Sample j is inside when -reach + (j + phase)·step < edge, so the count of inside samples is
        // (edge + reach)/step - phase + ½ on average.
        out[0] = -reach + (sum - 0.5 + phase) * step; out[1] = inside; out[2] = outside;
        // ∫ f(1 − f) over a linear ramp of width w is w/6: the ramp-equivalent transition width.
        out[3] = 6 * spread * step;
        out[4] = clipped ? 1 : 0;
        return out;
    }

    /** Set while {@link #interiorEdge} measures: a transition inside the marker has the next one a module away, no quiet zone beyond. */
    private boolean interior;
    private final double[] interiorOut = new double[5];

    /**
     * A transition inside the marker (cell to cell, cell to frame) at (bx, by) along the unit normal
     * (nx, ny), which points from the print's colour to the surround's: the edge's offset along the
     * normal, or NaN when the profile has too little contrast or reads a clipped pixel (evidence of nothing).
     */
    double interiorEdge(GrayU8 g, double bx, double by, double nx, double ny, double module, boolean light, double phase) {
        boolean was = guards;
        guards = true; interior = true; sampleStep = 1;
        try {
            double[] e = edgeAlong(g, bx, by, nx, ny, module, light, phase, interiorOut);
            return e == null || e[4] != 0 ? Double.NaN : e[0];
        } finally { guards = was; interior = false; }
    }

    /** The robust TLS line through px/py[0..n) into {@code out}: {x0, y0, dx, dy, rms, count}; null when degenerate. */
    private double[] fitLine(int n, double[] out) {
        return robustLine.fit(px, py, n, out);
    }

    static double[] intersect(double[] a, double[] b) { return intersect(a, b, new double[2]); }

    /** Intersection of lines {x0, y0, dx, dy, ...} a and b into {@code out}; null when parallel. */
    static double[] intersect(double[] a, double[] b, double[] out) {
        // a0 + s·da = b0 + t·db
        double det = a[2] * -b[3] - a[3] * -b[2];
        if (Math.abs(det) < 1e-9) return null;
        double rx = b[0] - a[0], ry = b[1] - a[1];
        double s = (rx * -b[3] - ry * -b[2]) / det;
        out[0] = a[0] + s * a[2]; out[1] = a[1] + s * a[3];
        return out;
    }
}

package org.autoid.pose.core.vision;

import org.autoid.pose.core.vision.image.GrayU8;

import java.util.Arrays;

/**
 * Side identification through a blur model, for frames the cell sampler ({@link SideReader})
 * cannot read: motion blur beyond about one module mixes neighbouring cells, so no sample of a
 * cell is clean, and it biases the edge fit. Analysis by synthesis: the marker of each 5-cell
 * pattern (marker.md layout) is drawn through the corners' homography, smeared by a straight
 * motion (vector d) and by the pixel's own footprint, and fitted to the pixels around the marker,
 * with a background level and a contrast from linear least squares.
 *
 * <ol>
 * <li>A coarse grid over the blur's length and direction scores all 32 patterns at the edge fit's
 * corners. The model is linear in its unknowns for a given blur: with bases 1, the outer rectangle O
 * and the cells C0..C4, pattern p predicts {@code a + b·(O − Σ_{dark i} Ci)}, so one 7×7 Gram matrix
 * per blur scores every pattern.</li>
 * <li>The best pattern's corners and blur are refined together by damped Gauss–Newton, which also
 * removes the edge fit's bias under blur; the reported corners are these.</li>
 * <li>All patterns are scored again around the refined blur; the closest rival gets its own
 * refinement.</li>
 * </ol>
 * The reading stands only when the winner is a side code, fits to within the noise, and its rival
 * leaves a clearly larger residual: a wrong side is worse than a missed frame (issue 3: "no wrong
 * side ever"). Not thread-safe; buffers are reused.
 */
public final class BlurModelReader {
    /**
     * A reading: side, whether the tentative axis is reversed, bits in reading order, margin 0..1,
     * refined corners (tentative order, like the input), blur length and direction found, fit
     * residual as a fraction of the contrast.
     */
    public static final class Reading {
        int side;
        boolean reversed;
        final int[] bits = new int[5];
        final double[] corners = new double[8];
        double margin, blurPx, blurDeg, residual;

        public Reading(int side, boolean reversed, int[] bits, double margin, double[] corners, double blurPx, double blurDeg, double residual) {
            set(side, reversed, bits, margin, corners, blurPx, blurDeg, residual);
        }

        private Reading() {}

        private Reading set(int side, boolean reversed, int[] bits, double margin, double[] corners, double blurPx, double blurDeg, double residual) {
            this.side = side; this.reversed = reversed; this.margin = margin; this.blurPx = blurPx; this.blurDeg = blurDeg; this.residual = residual;
            System.arraycopy(bits, 0, this.bits, 0, 5);
            System.arraycopy(corners, 0, this.corners, 0, 8);
            return this;
        }

        private Reading copy() { return new Reading(side, reversed, bits, margin, corners, blurPx, blurDeg, residual); }

        public int side() { return side; }
        public boolean reversed() { return reversed; }
        /** Bits in reading order (the reading's own array). */
        public int[] bits() { return bits; }
        public double margin() { return margin; }
        /** Refined corners, tentative order (the reading's own array). */
        public double[] corners() { return corners; }
        public double blurPx() { return blurPx; }
        public double blurDeg() { return blurDeg; }
        public double residual() { return residual; }
    }

    /** The rival pattern's residual sum of squares must exceed the winner's by this factor. */
    static final double MIN_RATIO = 2.0;
    /** The winning fit's RMS residual must stay below this fraction of the contrast. */
    static final double MAX_RESIDUAL = 0.12;
    /** Pixel footprint plus optics, as a box width in pixels. */
    private static final double FOOTPRINT_PX = 1.6;
    /** Blur lengths searched, in modules: below ~0.8 module the cell sampler reads the marker. */
    private static final double MAX_BLUR_MODULES = 2.4;
    /** Region fitted, in modules: the marker and most of its quiet zone, not the face edge beyond. */
    private static final double RX = 4.0, RY = 2.2;
    private static final double[] MARKER = MarkerCorners.OUTER;
    private static final int PARAMS = 10;

    private float[] px = new float[1024], py = new float[1024], val = new float[1024];
    private int n;
    private double delta, modulePx, tapPx;
    private boolean light;
    /** Why the last reading failed, formatted only when asked for ({@link #lastFailure()}). */
    private final Reason failure = new Reason();
    private boolean contradicts;
    // Issue 16 (q16a): the reading's homographies, parameter vectors, fit work and result are this reader's own.
    private final Homography toImage = new Homography(), toMarker = new Homography(), refinedH = new Homography(), residualH = new Homography();
    private final double[] hWork = new double[Homography.WORK], qFirst = new double[PARAMS], qRival = new double[PARAMS], mapped = new double[2];
    private final double[] trial = new double[PARAMS], normal = new double[PARAMS * PARAMS], gvec = new double[PARAMS], step = new double[PARAMS],
            start = new double[PARAMS], damped = new double[PARAMS * (PARAMS + 1)];
    private final int[] bitsRead = new int[5];
    private final Reading own = new Reading();
    private static final double[] REFINED_DL = {0, -0.15, 0.15}, REFINED_DT = {0, -12, 12};
    private final double[] e0 = new double[2], e1 = new double[2], basis = new double[6];
    private final double[] gram = new double[49], rhs = new double[7];
    /** Per pattern (bit i = cell i marker-coloured): best residual sum of squares, its blur vector, its contrast. */
    private final double[] bestSse = new double[32], bestDx = new double[32], bestDy = new double[32], bestContrast = new double[32];
    private double[] resid = new double[1024], model = new double[1024];
    private double[][] jac = new double[PARAMS][1024];
    private double fitContrast;

    /**
     * @param corners     outer corners of marker points (-3.5,-1.5), (3.5,-1.5), (3.5,1.5), (-3.5,1.5) (tentative axis)
     * @param minContrast least contrast accepted between marker and surround
     * @param light       whether the marker's foreground is light
     * @return the reading, or null with the reason in {@link #lastFailure()}
     */
    public Reading read(GrayU8 g, double[] corners, double minContrast, boolean light) {
        Reading r = readScratch(g, corners, minContrast, light);
        return r == null ? null : r.copy();
    }

    /** As {@link #read}, into this reader's own reading: valid until its next reading (issue 16). */
    Reading readScratch(GrayU8 g, double[] corners, double minContrast, boolean light) {
        failure.clear();
        contradicts = false;
        this.light = light;
        boolean fitted = toImage.refit(MARKER, corners, hWork);
        fitted &= toMarker.refit(corners, MARKER, hWork);
        if (!fitted) { failure.of("blur model: degenerate corners"); return null; }
        modulePx = MarkerCorners.modulePx(corners);
        if (!collect(g, toImage, toMarker)) return null;
        delta = FOOTPRINT_PX / modulePx;
        tapPx = Math.max(1.0, modulePx / 5);
        Arrays.fill(bestSse, Double.POSITIVE_INFINITY);

        // 1. Coarse grid, every second sample.
        coarseGrid(toMarker);
        int first = best(-1);
        if (!isSideCode(first)) { bits(failure.of("blur model: best pattern %d%d%d%d%d is not a side code"), first); contradicts = true; return null; }
        // Nothing marker-like even at the best blur: not worth refining (clutter, mostly).
        double coarseResidual = Math.sqrt(bestSse[first] / ((n + 1) / 2)) / Math.max(1e-9, Math.abs(bestContrast[first]));
        if (bestContrast[first] == 0 || coarseResidual > 2.5 * MAX_RESIDUAL) {
            failure.of("blur model does not fit (residual %.2f of the contrast)").d(coarseResidual);
            return null;
        }
        // 2. Refine corners and blur for the winner.
        double[] q = params(corners, bestDx[first], bestDy[first], qFirst);
        double sse1 = refine(q, first);
        if (!Double.isFinite(sse1)) { failure.of("blur model found no fit"); return null; }
        double c1 = fitContrast;
        // 3. Every pattern again, at the refined corners, around the refined blur (the fit reads q's corners only).
        Homography refined = refinedH.refit(q, MARKER, hWork) ? refinedH : null;
        if (refined == null) { failure.of("blur model: refined corners degenerate"); return null; }
        Arrays.fill(bestSse, Double.POSITIVE_INFINITY);
        double l = Math.hypot(q[8], q[9]), th = Math.atan2(-q[9], q[8]);
        for (double dl : REFINED_DL)
            for (double dt : REFINED_DT) {
                double ll = Math.max(0, l + dl * modulePx), tt = th + Math.toRadians(dt);
                score(refined, ll * Math.cos(tt), -ll * Math.sin(tt), 1);
            }
        int rival = best(first);
        double sse2 = bestSse[rival];
        if (sse2 < MIN_RATIO * 2 * sse1) {
            double[] q2 = params(q, bestDx[rival], bestDy[rival], qRival);
            sse2 = Math.min(sse2, refine(q2, rival));
        }

        // first is a side code (checked above): a light start and a dark stop at opposite ends.
        int p = first;
        boolean reversed = (p & 1) == 0;
        int[] bits = bitsRead;
        for (int i = 0; i < 5; i++) bits[i] = (p >> (reversed ? 4 - i : i)) & 1;
        int side = bits[1] * 4 + bits[2] * 2 + bits[3];
        double c = Math.abs(c1);
        if (c < minContrast) { failure.of("blur model: contrast %.0f too low").d(c); return null; }
        double residual = Math.sqrt(sse1 / n) / c;
        if (residual > MAX_RESIDUAL) { failure.of("blur model does not fit (residual %.2f of the contrast)").d(residual); return null; }
        double ratio = sse2 / Math.max(sse1, 1e-9);
        if (ratio < MIN_RATIO) {
            bits(bits(failure.of("blur model: patterns %d%d%d%d%d and %d%d%d%d%d fit almost equally (ratio %.2f)"), p), rival).d(ratio);
            contradicts = true;
            return null;
        }
        // own.set copies the first eight of q: the corners.
        return own.set(side, reversed, bits, Math.min(1, (ratio - 1) / 9), q, Math.hypot(q[8], q[9]),
                (Math.toDegrees(Math.atan2(-q[9], q[8])) % 180 + 180) % 180, residual);
    }

    private void coarseGrid(Homography toMarker) {
        score(toMarker, 0, 0, 2);
        double maxL = MAX_BLUR_MODULES * modulePx;
        for (int li = 1; li <= 4; li++)
            for (int ti = 0; ti < 6; ti++) {
                double l = li * maxL / 4, th = Math.toRadians(ti * 30);
                score(toMarker, l * Math.cos(th), -l * Math.sin(th), 2);
            }
    }

    public String lastFailure() { return failure.format(); }

    /** The last failure's reason itself (unformatted, valid until the next reading). */
    Reason lastReason() { return failure; }

    /**
     * Whether the last failure says the image shows another pattern (a non-side pattern, or two
     * patterns fitting alike), rather than that the model could not be fitted at all.
     */
    public boolean lastContradicts() { return contradicts; }

    /** Light start and dark stop cell at opposite ends, and bits other than 000 and 111 between. */
    private static boolean isSideCode(int p) {
        boolean forward = (p & 1) == 1 && (p & 16) == 0, backward = (p & 1) == 0 && (p & 16) != 0;
        int mid = (p >> 1) & 7;
        return (forward || backward) && mid != 0 && mid != 7;
    }

    /** The parameter vector (corners, blur vector) into {@code q}, returned; corners may be a vector of its own (its first 8 read). */
    private static double[] params(double[] corners, double dx, double dy, double[] q) {
        System.arraycopy(corners, 0, q, 0, 8);
        q[8] = dx; q[9] = dy;
        return q;
    }

    /** Pattern p's five bits (cell 0 first) as the next arguments of {@code r} (for %d%d%d%d%d). */
    private static Reason bits(Reason r, int p) {
        for (int i = 0; i < 5; i++) r.i((p >> i) & 1);
        return r;
    }

    /**
     * Pixels whose centres fall in the region. Samples are thinned to about four per module (a
     * checkerboard, then every k-th pixel) so the cost does not grow with the marker's size.
     */
    private boolean collect(GrayU8 g, Homography toImage, Homography toMarker) {
        double[] t = mapped;
        double x0 = Double.MAX_VALUE, y0 = Double.MAX_VALUE, x1 = -Double.MAX_VALUE, y1 = -Double.MAX_VALUE;
        for (int i = 0; i < 4; i++) {
            toImage.map((i == 1 || i == 2) ? RX : -RX, i >= 2 ? RY : -RY, t);
            x0 = Math.min(x0, t[0]); x1 = Math.max(x1, t[0]); y0 = Math.min(y0, t[1]); y1 = Math.max(y1, t[1]);
        }
        int ix0 = Math.max(0, (int) Math.floor(x0)), iy0 = Math.max(0, (int) Math.floor(y0));
        int ix1 = Math.min(g.width - 1, (int) Math.ceil(x1)), iy1 = Math.min(g.height - 1, (int) Math.ceil(y1));
        int step = Math.max(1, (int) Math.round(modulePx / 5.5));
        boolean checker = modulePx / step >= 4;
        n = 0;
        for (int y = iy0; y <= iy1; y += step) {
            int row = g.offset + y * g.stride;
            for (int x = ix0; x <= ix1; x += step) {
                if (checker && ((x / step + y / step) & 1) == 1) continue;
                toMarker.map(x + 0.5, y + 0.5, t);
                if (Math.abs(t[0]) > RX || Math.abs(t[1]) > RY) continue;
                if (n == px.length) grow();
                px[n] = x + 0.5f; py[n] = y + 0.5f; val[n] = g.data[row + x] & 0xFF;
                n++;
            }
        }
        double expected = 4 * RX * RY * modulePx * modulePx / (step * step) / (checker ? 2 : 1);
        if (n < 0.8 * expected || n < 60) { failure.of("blur model: marker region leaves the image"); return false; }
        if (resid.length < n) { resid = new double[px.length]; model = new double[px.length]; jac = new double[PARAMS][px.length]; }
        return true;
    }

    private void grow() {
        px = Arrays.copyOf(px, px.length * 2);
        py = Arrays.copyOf(py, py.length * 2);
        val = Arrays.copyOf(val, val.length * 2);
    }

    private int best(int except) {
        int b = -1;
        for (int p = 0; p < 32; p++) if (p != except && (b < 0 || bestSse[p] < bestSse[b])) b = p;
        return b;
    }

    /**
     * The blurred bases at sample i into {@link #basis}: O, C0..C4, each the mean over taps along the
     * motion segment of a δ-wide box's coverage. The segment's ends are mapped exactly, so
     * perspective is honoured.
     */
    private void bases(Homography toMarker, int i, double dx, double dy, int taps) {
        double x = px[i], y = py[i];
        toMarker.map(x - dx / 2, y - dy / 2, e0);
        toMarker.map(x + dx / 2, y + dy / 2, e1);
        double sx = e1[0] - e0[0], sy = e1[1] - e0[1], invDelta = 1 / delta;
        double o = 0, k0 = 0, k1 = 0, k2 = 0, k3 = 0, k4 = 0;
        for (int t = 0; t < taps; t++) {
            double f = (t + 0.5) / taps;
            double mx = e0[0] + f * sx, my = e0[1] + f * sy;
            // Rectangles are symmetric about their centres: coverage = clamp((half − |offset|)/δ + ½).
            double ay = Math.abs(my);
            double fyo = clamp((1.5 - ay) * invDelta + 0.5);
            if (fyo == 0) continue;
            o += fyo * clamp((3.5 - Math.abs(mx)) * invDelta + 0.5);
            double fyc = clamp((0.5 - ay) * invDelta + 0.5);
            if (fyc == 0) continue;
            double uc = mx + 2; // cell i is centred at uc = i; δ < 1, so at most two cells are touched
            if (uc < -1 || uc > 5) continue;
            k0 += fyc * clamp((0.5 - Math.abs(uc)) * invDelta + 0.5);
            k1 += fyc * clamp((0.5 - Math.abs(uc - 1)) * invDelta + 0.5);
            k2 += fyc * clamp((0.5 - Math.abs(uc - 2)) * invDelta + 0.5);
            k3 += fyc * clamp((0.5 - Math.abs(uc - 3)) * invDelta + 0.5);
            k4 += fyc * clamp((0.5 - Math.abs(uc - 4)) * invDelta + 0.5);
        }
        double inv = 1.0 / taps;
        basis[0] = o * inv; basis[1] = k0 * inv; basis[2] = k1 * inv; basis[3] = k2 * inv; basis[4] = k3 * inv; basis[5] = k4 * inv;
    }

    private int taps(double dx, double dy) { return Math.max(1, (int) Math.ceil(Math.hypot(dx, dy) / tapPx)); }

    /** Scores every pattern for blur vector (dx, dy) on every {@code stride}-th sample; keeps each pattern's best. */
    private void score(Homography toMarker, double dx, double dy, int stride) {
        int taps = taps(dx, dy);
        Arrays.fill(gram, 0);
        Arrays.fill(rhs, 0);
        double sumII = 0;
        double[] bs = basis;
        for (int i = 0; i < n; i += stride) {
            bases(toMarker, i, dx, dy, taps);
            double v = val[i];
            rhs[0] += v;
            gram[0] += 1;
            for (int j = 0; j < 6; j++) {
                double bj = bs[j];
                if (bj == 0) continue;
                rhs[j + 1] += bj * v;
                gram[j + 1] += bj;
                for (int k = j; k < 6; k++) gram[(j + 1) * 7 + k + 1] += bj * bs[k];
            }
            sumII += v * v;
        }
        for (int j = 1; j < 7; j++) for (int k = 1; k < j; k++) gram[j * 7 + k] = gram[k * 7 + j];
        double nn = gram[0], si = rhs[0], flat = sumII - si * si / nn;
        for (int p = 0; p < 32; p++) {
            // Pattern p's mask is O minus its dark cells: weights 1 on O, −1 on each dark cell.
            double s1 = gram[1], smi = rhs[1], s2 = gram[8];
            for (int c = 0; c < 5; c++) {
                if (((p >> c) & 1) == 1) continue;
                int j = c + 2;
                s1 -= gram[j];
                smi -= rhs[j];
                s2 += gram[j * 7 + j] - 2 * gram[7 + j];
                for (int c2 = c + 1; c2 < 5; c2++) if (((p >> c2) & 1) == 0) s2 += 2 * gram[j * 7 + c2 + 2];
            }
            double det = nn * s2 - s1 * s1, e = flat, bb = 0;
            if (det > 1e-9 * nn * nn) {
                bb = (nn * smi - s1 * si) / det;
                double aa = (si - bb * s1) / nn;
                if ((bb > 0) == light) e = sumII - aa * si - bb * smi;
                else bb = 0;
            }
            if (e < bestSse[p]) { bestSse[p] = e; bestDx[p] = dx; bestDy[p] = dy; bestContrast[p] = bb; }
        }
    }

    /**
     * Residuals of pattern p with parameters q (8 corner coordinates, blur vector) into {@code out},
     * level and contrast eliminated by least squares; returns the sum of squares (∞ if degenerate or
     * of the wrong polarity) and leaves the contrast in {@link #fitContrast}.
     */
    private double residuals(double[] q, int p, double[] out) {
        // The fit reads q's first eight entries only: its corners.
        Homography h = residualH.refit(q, MARKER, hWork) ? residualH : null;
        if (h == null) return Double.POSITIVE_INFINITY;
        int taps = taps(q[8], q[9]);
        double s1 = 0, s2 = 0, si = 0, smi = 0;
        for (int i = 0; i < n; i++) {
            bases(h, i, q[8], q[9], taps);
            double m = basis[0];
            for (int c = 0; c < 5; c++) if (((p >> c) & 1) == 0) m -= basis[c + 1];
            model[i] = m;
            double v = val[i];
            s1 += m; s2 += m * m; si += v; smi += m * v;
        }
        double det = n * s2 - s1 * s1;
        if (det <= 1e-9 * (double) n * n) return Double.POSITIVE_INFINITY;
        double bb = (n * smi - s1 * si) / det, aa = (si - bb * s1) / n;
        if ((bb > 0) != light) return Double.POSITIVE_INFINITY;
        double sse = 0;
        for (int i = 0; i < n; i++) {
            double r = val[i] - aa - bb * model[i];
            out[i] = r;
            sse += r * r;
        }
        fitContrast = bb;
        return sse;
    }

    /**
     * Damped Gauss–Newton on corners and blur for pattern p, forward-difference Jacobian; q is
     * updated in place. Returns the final sum of squares, with the contrast in {@link #fitContrast}.
     */
    private double refine(double[] q, int p) {
        double sse = residuals(q, p, resid);
        if (!Double.isFinite(sse)) return sse;
        double contrast = fitContrast, lambda = 1e-3;
        double[] trial = this.trial, a = normal, gvec = this.gvec, step = this.step;
        double[] r0 = resid, start = this.start;
        System.arraycopy(q, 0, start, 0, PARAMS);
        for (int it = 0; it < 5; it++) {
            for (int k = 0; k < PARAMS; k++) {
                double hk = k < 8 ? 0.05 : 0.2;
                System.arraycopy(q, 0, trial, 0, PARAMS);
                trial[k] += hk;
                double[] col = jac[k];
                if (!Double.isFinite(residuals(trial, p, col))) { Arrays.fill(col, 0, n, 0); continue; }
                for (int i = 0; i < n; i++) col[i] = (col[i] - r0[i]) / hk;
            }
            Arrays.fill(a, 0);
            Arrays.fill(gvec, 0);
            for (int j = 0; j < PARAMS; j++) {
                double[] cj = jac[j];
                double gj = 0;
                for (int i = 0; i < n; i++) gj += cj[i] * r0[i];
                gvec[j] = gj;
                for (int k = j; k < PARAMS; k++) {
                    double[] ck = jac[k];
                    double s = 0;
                    for (int i = 0; i < n; i++) s += cj[i] * ck[i];
                    a[j * PARAMS + k] = s; a[k * PARAMS + j] = s;
                }
            }
            boolean improved = false;
            for (int tries = 0; tries < 4 && !improved; tries++) {
                if (!solveDamped(a, gvec, lambda, step, damped)) { lambda *= 10; continue; }
                for (int k = 0; k < PARAMS; k++) trial[k] = q[k] - step[k];
                if (!withinBounds(trial, start)) { lambda *= 8; continue; }
                double[] out = spare();
                double s = residuals(trial, p, out);
                if (s < sse) {
                    double gain = (sse - s) / sse;
                    System.arraycopy(trial, 0, q, 0, PARAMS);
                    System.arraycopy(out, 0, r0, 0, n);
                    sse = s; contrast = fitContrast;
                    lambda = Math.max(1e-6, lambda / 3);
                    improved = true;
                    if (gain < 1e-4) it = 99;
                } else lambda *= 8;
            }
            if (!improved) break;
        }
        fitContrast = contrast;
        return sse;
    }

    /** Corners within a module of where they started, blur no longer than searched: beyond, the fit has lost the marker. */
    private boolean withinBounds(double[] q, double[] start) {
        for (int c = 0; c < 4; c++) if (Math.hypot(q[2 * c] - start[2 * c], q[2 * c + 1] - start[2 * c + 1]) > modulePx) return false;
        return Math.hypot(q[8], q[9]) <= 1.2 * MAX_BLUR_MODULES * modulePx;
    }

    private double[] spare = new double[0];

    private double[] spare() {
        if (spare.length < n) spare = new double[px.length];
        return spare;
    }

    /** (A + λ·diag A)·x = g by Gaussian elimination with partial pivoting. */
    private static boolean solveDamped(double[] a0, double[] g, double lambda, double[] x, double[] work) {
        int m = g.length;
        double[] a = work; // m·(m + 1), every entry written below
        for (int i = 0; i < m; i++) {
            for (int j = 0; j < m; j++) a[i * (m + 1) + j] = a0[i * m + j];
            a[i * (m + 1) + i] += lambda * Math.max(a0[i * m + i], 1e-9);
            a[i * (m + 1) + m] = g[i];
        }
        for (int col = 0; col < m; col++) {
            int piv = col;
            for (int r = col + 1; r < m; r++) if (Math.abs(a[r * (m + 1) + col]) > Math.abs(a[piv * (m + 1) + col])) piv = r;
            if (Math.abs(a[piv * (m + 1) + col]) < 1e-15) return false;
            if (piv != col) for (int k = 0; k <= m; k++) { double t = a[col * (m + 1) + k]; a[col * (m + 1) + k] = a[piv * (m + 1) + k]; a[piv * (m + 1) + k] = t; }
            for (int r = col + 1; r < m; r++) {
                double f = a[r * (m + 1) + col] / a[col * (m + 1) + col];
                if (f == 0) continue;
                for (int k = col; k <= m; k++) a[r * (m + 1) + k] -= f * a[col * (m + 1) + k];
            }
        }
        for (int i = m - 1; i >= 0; i--) {
            double s = a[i * (m + 1) + m];
            for (int k = i + 1; k < m; k++) s -= a[i * (m + 1) + k] * x[k];
            x[i] = s / a[i * (m + 1) + i];
        }
        return true;
    }

    private static double clamp(double d) { return d <= 0 ? 0 : d >= 1 ? 1 : d; }
}

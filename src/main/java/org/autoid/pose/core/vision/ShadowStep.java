package org.autoid.pose.core.vision;

/**
 * A shadow edge across a marker, seen in its dark print (issue 12, p12). Shading multiplies the
 * light, so a shadow band's edge cuts a row of dark references (sampled every half module along
 * the marker) into two flat runs, each reaching an end of the row, one at least {@link #STEP}
 * times the other, with at most one sample between them. A lamp's spot <em>adds</em> light: it
 * lifts the dark print into a smooth bump that falls off on both sides of its centre, so it makes
 * no flat run to a row's end with a sharp step beside it (highlight-cells: spots are centred on
 * the cell window, σ 0.4–1.5 modules).
 *
 * <p>Used by {@link SideReader} where the light print is clipped: a light cell clipped on the lit
 * side of such a step, beside references in the shade, is the print overexposed, not glare — but
 * only where the light the shaded print shows, carried to the lit side by the dark print's step,
 * reaches clipping ({@link #CLIPPING_EXPLAINED}).
 */
final class ShadowStep {
    /** Least ratio of the lit run's darkest sample to the shaded run's lightest (the suites' shadows darken by 30–60 %). */
    static final double STEP = 1.3;
    /** How much a run may vary and still be flat: a lighting gradient along the marker (a few per cent over 9 modules) and noise. */
    static final double FLAT = 1.06, FLAT_NOISE = 3;
    /** As {@link #FLAT} for a whole row (8 modules: a gradient of up to 0.5 across the frame adds its share), where the edge runs between the rows. */
    static final double FLAT_ROW = 1.15;
    /** Least samples in a run (one module). */
    static final int MIN_RUN = 3;
    /** The light the lit side must show, as the shaded side's light times the step, for clipping there to be the print's. */
    static final double CLIPPING_EXPLAINED = 240;

    /** Per row: the shaded run [shadeFrom, shadeTo], or shadeFrom = -1 (no shadow edge); the lit runs beside it (-1 / n where none). */
    private final int[] shadeFrom = new int[2], shadeTo = new int[2], litLeftEnd = new int[2], litRightStart = new int[2];
    private final double[] ratio = new double[2];

    /**
     * Finds on each of the two rows {@code dark[r][0..n)} (half a module apart) a flat shaded run
     * with a flat lit run beside it on at least one side, each lit run reaching the row's end: one
     * edge of a shadow band (lit, shade) or both (lit, shade, lit). The longest shaded run wins.
     */
    void find(double[][] dark, int n) {
        for (int r = 0; r < 2; r++) {
            shadeFrom[r] = -1;
            double[] d = dark[r];
            // Prefix (from the left end) and suffix (to the right end) extremes: each lit run tested in O(1).
            for (int i = 0; i < n; i++) {
                preMin[i] = i == 0 ? d[0] : Math.min(preMin[i - 1], d[i]);
                preMax[i] = i == 0 ? d[0] : Math.max(preMax[i - 1], d[i]);
                int j = n - 1 - i;
                sufMin[j] = i == 0 ? d[j] : Math.min(sufMin[j + 1], d[j]);
                sufMax[j] = i == 0 ? d[j] : Math.max(sufMax[j + 1], d[j]);
            }
            int bestLen = 0;
            for (int a = 0; a < n; a++) {
                double sMin = Double.POSITIVE_INFINITY, sMax = Double.NEGATIVE_INFINITY;
                for (int b = a; b < n; b++) {
                    sMin = Math.min(sMin, d[b]); sMax = Math.max(sMax, d[b]);
                    // A longer run is no flatter.
                    if (sMin < 4 || sMax > FLAT * sMin + FLAT_NOISE) break;
                    if (b - a + 1 < MIN_RUN || b - a + 1 <= bestLen) continue;
                    int left = litLeftOf(a, sMax), right = litRightOf(b + 1, n, sMax);
                    // Each side: the row's end, or a lit run to it; at least one lit run.
                    if ((a > 0 && left < 0) || (b < n - 1 && right < 0) || (left < 0 && right < 0)) continue;
                    bestLen = b - a + 1;
                    shadeFrom[r] = a; shadeTo[r] = b;
                    litLeftEnd[r] = left; litRightStart[r] = right;
                    double lit = 0; int m = 0;
                    if (left >= 0) for (int i = 0; i <= left; i++) { lit += d[i]; m++; }
                    if (right >= 0) for (int i = right; i < n; i++) { lit += d[i]; m++; }
                    ratio[r] = lit / m / mean(d, a, b + 1);
                }
            }
        }
        // A shadow edge along the marker, between its two rows: each row flat, one STEP above the other.
        litRow = -1;
        double m0 = min(dark[0], 0, n), x0 = max(dark[0], 0, n), m1 = min(dark[1], 0, n), x1 = max(dark[1], 0, n);
        if (Math.min(m0, m1) >= 4 && x0 <= FLAT_ROW * m0 + FLAT_NOISE && x1 <= FLAT_ROW * m1 + FLAT_NOISE) {
            if (m0 >= STEP * x1) litRow = 0;
            else if (m1 >= STEP * x0) litRow = 1;
            if (litRow >= 0) rowsRatio = mean(dark[litRow], 0, n) / mean(dark[1 - litRow], 0, n);
        }
    }

    private final double[] preMin = new double[MAX_N], preMax = new double[MAX_N], sufMin = new double[MAX_N], sufMax = new double[MAX_N];
    static final int MAX_N = 17;

    private int litRow;
    private double rowsRatio;

    /** The row lit beside a shadow edge that runs along the marker between its rows (the other one shaded), or -1. */
    int litRow() { return litRow; }

    /** The lit row's mean over the shaded row's. */
    double rowsRatio() { return rowsRatio; }

    /**
     * A lit run from the row's left end to just before a shaded run starting at a (at most one
     * sample between them: the edge's blur), flat, at least {@link #MIN_RUN} long, {@link #STEP}
     * above the shade's lightest sample: its last index, or -1.
     */
    private int litLeftOf(int a, double shadeMax) {
        for (int gap = 0; gap <= 1; gap++) {
            int e = a - 1 - gap;
            if (e + 1 < MIN_RUN) continue;
            if (preMax[e] <= FLAT * preMin[e] + FLAT_NOISE && preMin[e] >= STEP * shadeMax) return e;
        }
        return -1;
    }

    /** As {@link #litLeftOf}, a lit run from just after a shaded run ending before {@code from} to the row's right end: its first index, or -1. */
    private int litRightOf(int from, int n, double shadeMax) {
        for (int gap = 0; gap <= 1; gap++) {
            int st = from + gap;
            if (n - st < MIN_RUN) continue;
            if (sufMax[st] <= FLAT * sufMin[st] + FLAT_NOISE && sufMin[st] >= STEP * shadeMax) return st;
        }
        return -1;
    }

    /** Whether row r's lit run reaches its left end (else only its right end is lit). */
    boolean litLeft(int r) { return litLeftEnd[r] >= 0; }

    /** Whether row r's lit run reaches its right end. */
    boolean litRight(int r) { return litRightStart[r] >= 0; }

    /** Whether row r shows a shadow edge. */
    boolean stepped(int r) { return shadeFrom[r] >= 0; }

    /**
     * Whether sample index i of row r (same spacing as the dark row) lies on a lit side of the shade
     * or within one sample of an edge (a cell the edge crosses is partly lit).
     */
    boolean litAt(int r, int i) {
        if (shadeFrom[r] < 0) return false;
        return (litLeftEnd[r] >= 0 && i <= litLeftEnd[r] + 1) || (litRightStart[r] >= 0 && i >= litRightStart[r] - 1);
    }

    /**
     * Whether sample index i of row r lies at the shaded run, or within a module of it: the light
     * references, half a module nearer the marker's axis, meet an oblique edge elsewhere.
     */
    boolean nearShade(int r, int i) {
        return shadeFrom[r] >= 0 && i >= shadeFrom[r] - 2 && i <= shadeTo[r] + 2;
    }

    /** The lit runs' mean over the shaded run's on row r. */
    double ratio(int r) { return ratio[r]; }

    private static double min(double[] d, int a, int b) { double m = Double.POSITIVE_INFINITY; for (int i = a; i < b; i++) m = Math.min(m, d[i]); return m; }
    private static double max(double[] d, int a, int b) { double m = Double.NEGATIVE_INFINITY; for (int i = a; i < b; i++) m = Math.max(m, d[i]); return m; }
    private static double mean(double[] d, int a, int b) { double s = 0; for (int i = a; i < b; i++) s += d[i]; return s / (b - a); }
}

package org.autoid.pose.core.vision;

/**
 * Global threshold from the gray histogram (paper §4.2, Figure 5): the valley between the two
 * peaks of a bimodal histogram; Otsu's between-class variance maximum where the histogram has no
 * two clear peaks.
 */
public final class ThresholdSelector {
    public enum Method { BIMODAL_VALLEY, OTSU, LOCAL }

    /** The chosen threshold: pixels with gray &gt; {@code value} are light. Peaks are -1 for Otsu. */
    public record Choice(int value, Method method, int peakLow, int peakHigh) {}

    private ThresholdSelector() {}

    /** Length of the work array {@link #select(int[], double[])} needs. */
    public static final int WORK = 512;

    /** Allocates 4 KB of work space; the detector passes its own with {@link #select(int[], double[])}. */
    public static Choice select(int[] hist) { return select(hist, new double[WORK]); }

    /** As {@link #select(int[])}, smoothing in {@code work} ({@link #WORK} doubles, any content). */
    public static Choice select(int[] hist, double[] work) {
        int[] c = new int[CHOICE];
        select(hist, work, c);
        return choice(c);
    }

    /** Length of the array {@link #select(int[], double[], int[])} fills: value, method (ordinal), low and high peak. */
    static final int CHOICE = 4;
    private static final Method[] METHODS = Method.values();

    /** The choice {@link #select(int[], double[], int[])} wrote into {@code c}. */
    static Choice choice(int[] c) { return new Choice(c[0], METHODS[c[1]], c[2], c[3]); }

    static Method method(int[] c) { return METHODS[c[1]]; }

    /** As {@link #select(int[], double[])}, into {@code c} ({@link #CHOICE} ints) instead of a new {@link Choice}: the detector's path, allocation-free (issue 16). */
    static void select(int[] hist, double[] work, int[] c) {
        double[] sm = smooth(hist, work);
        int p1 = 0;
        for (int i = 1; i < 256; i++) if (sm[i] > sm[p1]) p1 = i;
        // Second peak: the level farthest from the first, weighted by its height (two-peaks method).
        int p2 = -1;
        double best = 0;
        for (int i = 0; i < 256; i++) {
            if (!isLocalMax(sm, i)) continue;
            double score = (double) (i - p1) * (i - p1) * sm[i];
            if (score > best) { best = score; p2 = i; }
        }
        if (p2 >= 0 && Math.abs(p2 - p1) >= 16) {
            int lo = Math.min(p1, p2), hi = Math.max(p1, p2);
            int valley = lo;
            for (int i = lo; i <= hi; i++) if (sm[i] < sm[valley]) valley = i;
            double lower = Math.min(sm[lo], sm[hi]);
            long total = 0;
            for (int h : hist) total += h;
            // Bimodal: both peaks carry real mass and the valley is clearly lower than either.
            if (lower >= 1e-3 * total && sm[valley] <= 0.5 * lower) {
                // Centre of the flat valley floor rather than its first bin.
                int a = valley, b = valley;
                while (b + 1 < hi && sm[b + 1] <= sm[valley] * 1.05 + 1e-9) b++;
                while (a - 1 > lo && sm[a - 1] <= sm[valley] * 1.05 + 1e-9) a--;
                set(c, (a + b) / 2, Method.BIMODAL_VALLEY, lo, hi);
                return;
            }
        }
        set(c, otsu(hist), Method.OTSU, -1, -1);
    }

    static void set(int[] c, int value, Method method, int peakLow, int peakHigh) {
        c[0] = value; c[1] = method.ordinal(); c[2] = peakLow; c[3] = peakHigh;
    }

    /** Otsu's threshold: maximises the between-class variance; light class is gray &gt; t. */
    public static int otsu(int[] hist) {
        long total = 0;
        double sumAll = 0;
        for (int i = 0; i < 256; i++) { total += hist[i]; sumAll += (double) i * hist[i]; }
        if (total == 0) return 127;
        double sumB = 0, bestVar = -1;
        long wB = 0;
        int best = 127;
        for (int t = 0; t < 255; t++) {
            wB += hist[t];
            if (wB == 0) continue;
            long wF = total - wB;
            if (wF == 0) break;
            sumB += (double) t * hist[t];
            double mB = sumB / wB, mF = (sumAll - sumB) / wF;
            double var = (double) wB * wF * (mB - mF) * (mB - mF);
            if (var > bestVar) { bestVar = var; best = t; }
        }
        return best;
    }

    /**
     * Otsu's threshold over the bins {@code lo..hi} only (the other bins ignored): splits one class
     * of a first threshold again, e.g. a light table from the lighter print.
     */
    public static int otsu(int[] hist, int lo, int hi) { return otsu(hist, lo, hi, new int[256]); }

    /** As {@link #otsu(int[], int, int)}, the bins copied into the caller's {@code part} (256 ints, overwritten; issue 16). */
    static int otsu(int[] hist, int lo, int hi, int[] part) {
        java.util.Arrays.fill(part, 0);
        for (int i = Math.max(0, lo); i <= Math.min(255, hi); i++) part[i] = hist[i];
        return otsu(part);
    }

    private static boolean isLocalMax(double[] s, int i) {
        double v = s[i];
        if (v <= 0) return false;
        return (i == 0 || v >= s[i - 1]) && (i == 255 || v > s[i + 1]);
    }

    /** Two passes of a 5-bin box filter: removes the comb a JPEG or gain step leaves in histograms. */
    static double[] smooth(int[] hist) { return java.util.Arrays.copyOf(smooth(hist, new double[WORK]), 256); }

    /** Smooths into {@code work}: the result is its first 256 entries (the rest is the intermediate pass). */
    private static double[] smooth(int[] hist, double[] work) {
        for (int i = 0; i < 256; i++) work[i] = hist[i];
        for (int pass = 0; pass < 2; pass++) {
            // pass 0: work[0..256) -> work[256..512); pass 1: back.
            int from = pass == 0 ? 0 : 256, to = 256 - from;
            for (int i = 0; i < 256; i++) {
                double s = 0; int n = 0;
                for (int k = i - 2; k <= i + 2; k++) if (k >= 0 && k < 256) { s += work[from + k]; n++; }
                work[to + i] = s / n;
            }
        }
        return work;
    }
}

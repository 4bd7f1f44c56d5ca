package org.autoid.pose.core.vision;

import org.autoid.pose.core.vision.image.GrayU8;

/**
 * Pattern isolation (paper §4.3) in linear time: the frame is thresholded on the fly into row runs
 * of foreground pixels, runs touching a run of the previous row (8-connectivity: columns may
 * differ by one) are merged with union-find, and the collection features are summed per run in
 * closed form. The paper's pixel-by-pixel scan was O(n²) (§6.3); this is O(pixels + runs).
 * Not thread-safe: one labeler per thread, its buffers reused from frame to frame.
 */
public final class CollectionLabeler {
    private int[] parent = new int[1024];
    private int[] runY = new int[1024], runS = new int[1024], runE = new int[1024];
    private int runs;

    /**
     * Labels the foreground of {@code g}: gray &gt; threshold when {@code lightForeground}, else
     * gray ≤ threshold. The threshold is {@code local}'s per-tile value when given, else {@code global}.
     */
    public PixelCollections label(GrayU8 g, boolean lightForeground, int global, LocalThreshold local, PixelCollections out) {
        runs = 0;
        int prevStart = 0, prevEnd = 0;
        int w = g.width;
        byte[] d = g.data;
        for (int y = 0; y < g.height; y++) {
            int rowStart = runs, base = g.offset + y * g.stride;
            if (local == null) scanRow(d, base, w, y, global, lightForeground);
            else {
                int tile = local.tileSize(), ty = y / tile;
                boolean in = false;
                int start = 0;
                for (int x0 = 0, tx = 0; x0 < w; x0 += tile, tx++) {
                    int t = local.tileThreshold(tx, ty), x1 = Math.min(w, x0 + tile);
                    for (int x = x0; x < x1; x++) {
                        int v = d[base + x] & 0xFF;
                        boolean f = lightForeground ? v > t : v <= t;
                        if (f != in) {
                            if (f) start = x; else addRun(y, start, x - 1);
                            in = f;
                        }
                    }
                }
                if (in) addRun(y, start, w - 1);
            }
            connect(rowStart, prevStart, prevEnd);
            prevStart = rowStart;
            prevEnd = runs;
        }
        return resolve(out);
    }

    private void scanRow(byte[] d, int base, int w, int y, int t, boolean light) {
        int x = 0;
        while (x < w) {
            // Skip background, then take the run of foreground: two tight loops, no state flag.
            if (light) {
                while (x < w && (d[base + x] & 0xFF) <= t) x++;
                if (x >= w) break;
                int s = x;
                while (x < w && (d[base + x] & 0xFF) > t) x++;
                addRun(y, s, x - 1);
            } else {
                while (x < w && (d[base + x] & 0xFF) > t) x++;
                if (x >= w) break;
                int s = x;
                while (x < w && (d[base + x] & 0xFF) <= t) x++;
                addRun(y, s, x - 1);
            }
        }
    }

    private void addRun(int y, int s, int e) {
        if (runs == runS.length) {
            int n = runs * 2;
            runY = java.util.Arrays.copyOf(runY, n); runS = java.util.Arrays.copyOf(runS, n);
            runE = java.util.Arrays.copyOf(runE, n); parent = java.util.Arrays.copyOf(parent, n);
        }
        runY[runs] = y; runS[runs] = s; runE[runs] = e; parent[runs] = runs;
        runs++;
    }

    /** Unions each run of the current row with the runs of the previous row it touches (8-connected). */
    private void connect(int rowStart, int prevStart, int prevEnd) {
        int j = prevStart;
        for (int i = rowStart; i < runs; i++) {
            int s = runS[i], e = runE[i];
            while (j < prevEnd && runE[j] + 1 < s) j++;
            for (int k = j; k < prevEnd && runS[k] <= e + 1; k++) union(i, k);
        }
    }

    private int find(int a) {
        while (parent[a] != a) { parent[a] = parent[parent[a]]; a = parent[a]; }
        return a;
    }

    private void union(int a, int b) {
        a = find(a); b = find(b);
        if (a == b) return;
        // Roots always point to the smaller index, so resolve() can label in one forward pass.
        if (a < b) parent[b] = a; else parent[a] = b;
    }

    private PixelCollections resolve(PixelCollections o) {
        int n = runs;
        if (o.runLabel.length < n) {
            int cap = Math.max(n, o.runLabel.length * 2);
            o.runLabel = new int[cap]; o.nextRun = new int[cap];
        }
        o.runY = runY; o.runS = runS; o.runE = runE;
        o.runCount = n;
        int count = 0;
        for (int i = 0; i < n; i++) {
            int lab = parent[i] == i ? count++ : o.runLabel[find(i)];
            o.runLabel[i] = lab;
        }
        if (o.area.length < count) grow(o, Math.max(count, o.area.length * 2));
        java.util.Arrays.fill(o.area, 0, count, 0);
        java.util.Arrays.fill(o.firstRun, 0, count, -1);
        for (int i = 0; i < n; i++) {
            int c = o.runLabel[i], s = runS[i], e = runE[i], y = runY[i];
            long len = e - s + 1;
            long sumX = (long) (s + e) * len / 2;
            long sumXX = sq(e) - sq(s - 1);
            if (o.area[c] == 0) {
                o.minX[c] = s; o.maxX[c] = e; o.minY[c] = y; o.maxY[c] = y;
                o.sx[c] = 0; o.sy[c] = 0; o.sxx[c] = 0; o.sxy[c] = 0; o.syy[c] = 0;
            } else {
                if (s < o.minX[c]) o.minX[c] = s;
                if (e > o.maxX[c]) o.maxX[c] = e;
                if (y > o.maxY[c]) o.maxY[c] = y;
            }
            o.area[c] += (int) len;
            o.sx[c] += sumX; o.sy[c] += len * y;
            o.sxx[c] += sumXX; o.sxy[c] += sumX * y; o.syy[c] += len * y * y;
            o.nextRun[i] = o.firstRun[c];
            o.firstRun[c] = i;
        }
        o.count = count;
        return o;
    }

    /** Σ_{x=0}^{n} x² (n ≥ -1). */
    private static long sq(long n) { return n < 0 ? 0 : n * (n + 1) * (2 * n + 1) / 6; }

    private static void grow(PixelCollections o, int cap) {
        o.area = new int[cap]; o.minX = new int[cap]; o.maxX = new int[cap]; o.minY = new int[cap]; o.maxY = new int[cap];
        o.firstRun = new int[cap];
        o.sx = new long[cap]; o.sy = new long[cap]; o.sxx = new long[cap]; o.sxy = new long[cap]; o.syy = new long[cap];
    }
}

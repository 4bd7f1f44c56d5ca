package org.autoid.pose.core.vision;

import org.autoid.pose.core.vision.image.GrayU8;

/**
 * Tile-based local threshold for uneven light, shadows and gradients: each tile's threshold is
 * the mid-level of the minimum and maximum over its 3×3 tile neighbourhood (block min-max, as in
 * BoofCV's ThresholdBlockMinMax). Tiles without contrast take the global threshold, so flat
 * regions neither sprout nor swallow collections.
 */
public final class LocalThreshold {
    private int tile, tilesX, tilesY;
    private int[] tmin = new int[0], tmax = new int[0];
    private long[] tsum = new long[0];
    private byte[] thr = new byte[0];

    /** Tile edge in pixels for an image: about 1/24 of its short side, between 8 and 64. */
    public static int tileFor(int width, int height) {
        return Math.max(8, Math.min(64, Math.min(width, height) / 24));
    }

    /** Computes the per-tile thresholds; {@link #threshold(int, int)} then reads them. */
    public void compute(GrayU8 g, int tileSize, int globalThreshold, int minContrast) {
        compute(g, tileSize, globalThreshold, minContrast, false);
    }

    /**
     * With {@code mean}, a contrasty tile's threshold is the mean gray of its 3×3 neighbourhood
     * instead of the mid-level of its extremes: where a hard shadow edge crosses a marker the
     * extremes come from the lit side and would push the shaded half under the threshold, while
     * the mean falls between the shaded marker and the lit face.
     */
    public void compute(GrayU8 g, int tileSize, int globalThreshold, int minContrast, boolean mean) {
        tile = tileSize;
        tilesX = (g.width + tile - 1) / tile;
        tilesY = (g.height + tile - 1) / tile;
        int n = tilesX * tilesY;
        if (tmin.length < n) { tmin = new int[n]; tmax = new int[n]; tsum = new long[n]; thr = new byte[n]; }
        java.util.Arrays.fill(tsum, 0, n, 0);
        java.util.Arrays.fill(tmin, 0, n, 255);
        java.util.Arrays.fill(tmax, 0, n, 0);
        byte[] d = g.data;
        for (int y = 0; y < g.height; y++) {
            int row = (y / tile) * tilesX, base = g.offset + y * g.stride;
            for (int tx = 0; tx < tilesX; tx++) {
                int x0 = tx * tile, x1 = Math.min(g.width, x0 + tile);
                int mn = tmin[row + tx], mx = tmax[row + tx];
                long sum = 0;
                for (int i = base + x0, e = base + x1; i < e; i++) {
                    int v = d[i] & 0xFF;
                    sum += v;
                    if (v < mn) mn = v;
                    if (v > mx) mx = v;
                }
                tmin[row + tx] = mn; tmax[row + tx] = mx; tsum[row + tx] += sum;
            }
        }
        for (int ty = 0; ty < tilesY; ty++)
            for (int tx = 0; tx < tilesX; tx++) {
                int mn = 255, mx = 0;
                long sum = 0, count = 0;
                for (int j = Math.max(0, ty - 1); j <= Math.min(tilesY - 1, ty + 1); j++)
                    for (int i = Math.max(0, tx - 1); i <= Math.min(tilesX - 1, tx + 1); i++) {
                        mn = Math.min(mn, tmin[j * tilesX + i]);
                        mx = Math.max(mx, tmax[j * tilesX + i]);
                        sum += tsum[j * tilesX + i];
                        count += (long) Math.min(tile, g.width - i * tile) * Math.min(tile, g.height - j * tile);
                    }
                int local = mean ? (int) (sum / count) : (mn + mx) / 2;
                thr[ty * tilesX + tx] = (byte) (mx - mn < minContrast ? globalThreshold : local);
            }
    }

    public int tileSize() { return tile; }
    public int tilesX() { return tilesX; }

    /** Threshold of the tile holding pixel (x, y): light means gray &gt; threshold. */
    public int threshold(int x, int y) { return thr[(y / tile) * tilesX + x / tile] & 0xFF; }

    /** Threshold of tile (tx, ty). */
    public int tileThreshold(int tx, int ty) { return thr[ty * tilesX + tx] & 0xFF; }
}

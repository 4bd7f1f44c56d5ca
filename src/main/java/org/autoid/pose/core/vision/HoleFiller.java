package org.autoid.pose.core.vision;

/**
 * Pattern localization (paper §4.4): fills the holes of one collection — the paper turns black
 * pixels white when they are enclosed by white — and takes the moments of the solid result.
 * Works on a mask of the collection's bounding box with a one-pixel margin: the background is
 * flood-filled (4-connected, the dual of 8-connected foreground) from the margin, and every pixel
 * it does not reach belongs to the filled bar. Cost is the bounding box area, only for candidates.
 */
public final class HoleFiller {
    private static final byte BG = 0, FG = 1, OUTSIDE = 2;
    private byte[] mask = new byte[0];
    private int[] stack = new int[0];
    private int mw, mh, ox, oy;

    public FilledBar fill(PixelCollections pc, int c) {
        ox = pc.minX(c) - 1; oy = pc.minY(c) - 1;
        mw = pc.maxX(c) - pc.minX(c) + 3; mh = pc.maxY(c) - pc.minY(c) + 3;
        int n = mw * mh;
        if (mask.length < n) { mask = new byte[n]; stack = new int[n]; }
        java.util.Arrays.fill(mask, 0, n, BG);
        for (int r = pc.firstRun(c); r >= 0; r = pc.nextRun(r)) {
            int row = (pc.runY(r) - oy) * mw - ox;
            java.util.Arrays.fill(mask, row + pc.runStart(r), row + pc.runEnd(r) + 1, FG);
        }
        floodOutside();
        int holes = countHoles();
        // Moments of every pixel not reached from outside: the collection plus its holes.
        long a = 0, sx = 0, sy = 0, sxx = 0, sxy = 0, syy = 0;
        for (int y = 1; y < mh - 1; y++) {
            int row = y * mw;
            for (int x = 1; x < mw - 1; x++) {
                if (mask[row + x] != OUTSIDE) { a++; sx += x; sy += y; sxx += (long) x * x; sxy += (long) x * y; syy += (long) y * y; }
            }
        }
        double mx = (double) sx / a, my = (double) sy / a;
        return FilledBar.fromMoments((int) a, holes, mx + ox + 0.5, my + oy + 0.5,
                (double) sxx / a - mx * mx, (double) sxy / a - mx * my, (double) syy / a - my * my);
    }

    private void floodOutside() {
        int sp = 0;
        stack[sp++] = 0;
        mask[0] = OUTSIDE;
        while (sp > 0) {
            int p = stack[--sp], x = p % mw, y = p / mw;
            if (x > 0 && mask[p - 1] == BG) { mask[p - 1] = OUTSIDE; stack[sp++] = p - 1; }
            if (x < mw - 1 && mask[p + 1] == BG) { mask[p + 1] = OUTSIDE; stack[sp++] = p + 1; }
            if (y > 0 && mask[p - mw] == BG) { mask[p - mw] = OUTSIDE; stack[sp++] = p - mw; }
            if (y < mh - 1 && mask[p + mw] == BG) { mask[p + mw] = OUTSIDE; stack[sp++] = p + mw; }
        }
    }

    /** Counts 4-connected background components left inside; marks them FG (filled) as it goes. */
    private int countHoles() {
        int holes = 0;
        for (int p = 0, n = mw * mh; p < n; p++) {
            if (mask[p] != BG) continue;
            holes++;
            int sp = 0;
            stack[sp++] = p;
            mask[p] = FG;
            while (sp > 0) {
                int q = stack[--sp], x = q % mw;
                if (x > 0 && mask[q - 1] == BG) { mask[q - 1] = FG; stack[sp++] = q - 1; }
                if (x < mw - 1 && mask[q + 1] == BG) { mask[q + 1] = FG; stack[sp++] = q + 1; }
                if (q >= mw && mask[q - mw] == BG) { mask[q - mw] = FG; stack[sp++] = q - mw; }
                if (q + mw < n && mask[q + mw] == BG) { mask[q + mw] = FG; stack[sp++] = q + mw; }
            }
        }
        return holes;
    }
}

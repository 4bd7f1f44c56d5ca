package org.autoid.pose.core.vision;

/**
 * Pattern localization (paper §4.4): fills the holes of one collection — the paper turns black
 * pixels white when they are enclosed by white — and takes the moments of the solid result.
 * Works on a mask of the collection's bounding box with a one-pixel margin: the background is
 * flood-filled (4-connected, the dual of 8-connected foreground) from the margin, and every pixel
 * it does not reach belongs to the filled bar. Cost is the bounding box area, only for candidates.
 *
 * <p>The mask has one more ring of WALL around the margin, so the fills need no coordinate
 * checks (no division or bounds test per pixel): a wall is never background.
 */
public final class HoleFiller {
    private static final byte BG = 0, FG = 1, OUTSIDE = 2, WALL = 3;
    private byte[] mask = new byte[0];
    private int[] stack = new int[0];
    /** Mask width and height including the margin and the wall ring; box origin (margin pixel) in image pixels. */
    private int mw, mh, ox, oy;

    /** The filled bar of collection c (a new bar). */
    public FilledBar fill(PixelCollections pc, int c) { return fill(pc, c, new FilledBar()); }

    /** As {@link #fill(PixelCollections, int)}, into this filler's own bar: valid until its next fill (issue 16). */
    FilledBar fillScratch(PixelCollections pc, int c) { return fill(pc, c, own); }

    private final FilledBar own = new FilledBar();

    private FilledBar fill(PixelCollections pc, int c, FilledBar out) {
        ox = pc.minX(c) - 1; oy = pc.minY(c) - 1;
        mw = pc.maxX(c) - pc.minX(c) + 5; mh = pc.maxY(c) - pc.minY(c) + 5;
        int n = mw * mh;
        if (mask.length < n) { mask = new byte[n]; stack = new int[n]; }
        java.util.Arrays.fill(mask, 0, n, BG);
        java.util.Arrays.fill(mask, 0, mw, WALL);
        java.util.Arrays.fill(mask, n - mw, n, WALL);
        for (int y = 1; y < mh - 1; y++) { mask[y * mw] = WALL; mask[y * mw + mw - 1] = WALL; }
        for (int r = pc.firstRun(c); r >= 0; r = pc.nextRun(r)) {
            // Image (x, y) is mask (x - ox + 1, y - oy + 1).
            int row = (pc.runY(r) - oy + 1) * mw - ox + 1;
            java.util.Arrays.fill(mask, row + pc.runStart(r), row + pc.runEnd(r) + 1, FG);
        }
        flood(mw + 1, BG, OUTSIDE);
        int holes = 0;
        for (int y = 2; y < mh - 2; y++)
            for (int p = y * mw + 2, e = p + mw - 4; p < e; p++)
                if (mask[p] == BG) { holes++; flood(p, BG, FG); }
        // Moments of every pixel not reached from outside: the collection plus its holes (box pixels x, y from 1).
        long a = 0, sx = 0, sy = 0, sxx = 0, sxy = 0, syy = 0;
        for (int y = 1; y < mh - 3; y++) {
            int row = (y + 1) * mw + 1;
            long ra = 0, rsx = 0, rsxx = 0;
            for (int x = 1; x < mw - 3; x++)
                if (mask[row + x] != OUTSIDE) { ra++; rsx += x; rsxx += (long) x * x; }
            a += ra; sx += rsx; sxx += rsxx; sy += ra * y; sxy += rsx * y; syy += ra * y * y;
        }
        double mx = (double) sx / a, my = (double) sy / a;
        return out.setFromMoments((int) a, holes, mx + ox + 0.5, my + oy + 0.5,
                (double) sxx / a - mx * mx, (double) sxy / a - mx * my, (double) syy / a - my * my);
    }

    /** 4-connected fill of the {@code from} pixels reachable from {@code seed}, set to {@code to}. */
    private void flood(int seed, byte from, byte to) {
        byte[] m = mask;
        int[] st = stack;
        int sp = 0, w = mw;
        st[sp++] = seed;
        m[seed] = to;
        while (sp > 0) {
            int p = st[--sp];
            if (m[p - 1] == from) { m[p - 1] = to; st[sp++] = p - 1; }
            if (m[p + 1] == from) { m[p + 1] = to; st[sp++] = p + 1; }
            if (m[p - w] == from) { m[p - w] = to; st[sp++] = p - w; }
            if (m[p + w] == from) { m[p + w] = to; st[sp++] = p + w; }
        }
    }
}

package org.autoid.pose.core.vision.region;

import org.autoid.pose.core.vision.image.RgbU8;

import java.util.List;

/**
 * Tells whether something changed in the frame away from every expected marker: a box put down,
 * slid into view, or uncovered, whose marker the region search would otherwise find only at its
 * next whole-frame search (issue 13: a new box's marker must be seen before the read that names it,
 * or the binder waits a poll). It keeps a decimated gray grid — one pixel of each
 * {@code step × step} cell, about {@value #COLUMNS} columns whatever the frame size — and compares
 * each frame's grid with the previous frame's. A cell counts when its gray moved by more than the
 * threshold and its centre lies outside every expected marker's disc grown by {@code grow} (the
 * disc covers the marker; the box around it, which moves with it, reaches farther). At least
 * {@code minCells} such cells: changed.
 *
 * <p>The grid's rows are read in {@code phases} interleaved sets, one set a frame, each compared with its own last
 * reading ({@code phases} frames before): a box spans many rows (8–12 at 5 cm), so one set sees it in the frame it
 * appears in, at a {@code phases}-th of the grid's cost (issue 16: the grid was a third of a tracked frame, memory-bound).
 *
 * <p>Cost: one gray per cell read, 3 072 cells (64 × 48) at 640×480 or 320×240 over {@code phases} frames, and a look at
 * the hints only for the cells that changed (docs/performance.md). Not thread-safe: one per detection thread.
 */
public final class ChangeDetector {
    /** Columns of the grid: the cell side is the frame width over this (at least 2 px): 5 px at 320×240, 10 at 640×480. */
    public static final int COLUMNS = 64;
    /** Gray levels a cell must move by: above sensor noise and JPEG ringing (the bench's noise, σ 2 with JPEG q95, moved no cell of a still scene that far). */
    public static final int DEFAULT_THRESHOLD = 40;
    /** Changed cells needed: a box (5 cm across is 8–10 cells at the rig's 320×240) changes many, one noisy pixel one. */
    public static final int DEFAULT_MIN_CELLS = 3;
    /**
     * The expected marker's disc (its half diagonal + 2 modules + 4 px, {@link LastDetections}) is grown this much to
     * cover the box moving around it: the sample box's top reaches 1.7 discs from its centre. More leaves out boxes put
     * down next to a tracked one (the 8-box script's middle slot, 60 mm from two others); less makes moving boxes
     * count (measured on the demo script, docs/performance.md).
     */
    public static final double DEFAULT_GROW = 1.8;
    /**
     * Row sets the station's grid is read in, one a frame: rows 6 cells apart (60 px at 640×480), so a box of the samples'
     * class (its 5 cm faces 8–12 rows) still gives one or two rows of changed cells in the frame it appears in — 27 to 32
     * for the demo's arrivals, against 3 needed (TableChangeTest; 40–50 with 4 sets).
     */
    public static final int DEFAULT_PHASES = 6;

    private final int threshold, minCells, columns, phases;
    private int phase;
    /** Per row set, the hints (u, v, r triples) of its last reading: a cell that changed there is explained by a marker then too. */
    private double[][] setHints = new double[0][];
    private int[] setHintCount = new int[0];
    private double[] scratchHints = new double[0];
    private final double grow;
    private byte[] grid = new byte[0];
    private int width = -1, height = -1, step, cols, rows;
    private int changed;
    /** Kept so the JIT keeps the rows' first reads. */
    private int touched;
    private int minX, minY, maxX, maxY;

    /** A grid read whole on every frame. */
    public ChangeDetector(int threshold, int minCells, double grow) {
        this(threshold, minCells, grow, COLUMNS, 1);
    }

    /** A grid read whole on every frame. @param columns grid columns (the cell side is the frame width over this) */
    public ChangeDetector(int threshold, int minCells, double grow, int columns) {
        this(threshold, minCells, grow, columns, 1);
    }

    /**
     * @param columns grid columns (the cell side is the frame width over this)
     * @param phases  interleaved row sets, one read a frame (1: the whole grid every frame)
     */
    public ChangeDetector(int threshold, int minCells, double grow, int columns, int phases) {
        if (columns < 4) throw new IllegalArgumentException("grid columns must be at least 4, not " + columns);
        if (phases < 1 || phases > 16) throw new IllegalArgumentException("grid row sets must be 1..16, not " + phases);
        this.columns = columns;
        this.phases = phases;
        if (threshold < 1 || threshold > 254) throw new IllegalArgumentException("change threshold must be 1..254 gray levels, not " + threshold);
        if (minCells < 1) throw new IllegalArgumentException("changed cells needed must be at least 1, not " + minCells);
        if (!(grow >= 1)) throw new IllegalArgumentException("hint growth must be at least 1, not " + grow);
        this.threshold = threshold;
        this.minCells = minCells;
        this.grow = grow;
    }

    /** A grid read whole on every frame, with the default thresholds. */
    public ChangeDetector() {
        this(DEFAULT_THRESHOLD, DEFAULT_MIN_CELLS, DEFAULT_GROW);
    }

    /** The station's: the default thresholds, the grid read in {@link #DEFAULT_PHASES} row sets. */
    public static ChangeDetector interleaved() {
        return new ChangeDetector(DEFAULT_THRESHOLD, DEFAULT_MIN_CELLS, DEFAULT_GROW, COLUMNS, DEFAULT_PHASES);
    }

    /**
     * Samples {@code frame} into this frame's rows of the grid (all of them on a first frame) and compares them with
     * their last reading. True when at least {@code minCells} cells changed outside every hint's grown disc, and on the
     * first frame (or one of another size): there is nothing to compare with.
     */
    public boolean changedOutside(RgbU8 frame, List<SearchHint> hints) {
        boolean fresh = frame.width != width || frame.height != height;
        if (fresh) resize(frame.width, frame.height);
        changed = 0;
        minX = minY = Integer.MAX_VALUE;
        maxX = maxY = Integer.MIN_VALUE;
        byte[] d = frame.data, g = grid;
        int half = step / 2, th = threshold;
        int j0 = fresh ? 0 : phase, dj = fresh ? 1 : phases;
        // A cell is compared with its reading `phases` frames ago: a tracked box moved that far since, and what it
        // uncovered lies in the disc it had then.
        double[] before = setHints[phase];
        int beforeN = fresh ? 0 : setHintCount[phase];
        int nowN = hints.size();
        double[] now = copy(hints, scratchHints);
        // Issue 16: one read of each sampled row first, so the rows' page walks and first cache misses overlap instead of
        // queueing a row at a time behind the row loop (the frame is cold: 43 against 47-57 us a 640x480 grid, same values).
        int touch = 0;
        for (int j = j0; j < rows; j += dj) touch += d[frame.offset + (j * step + half) * frame.stride + 3 * half];
        touched = touch;
        for (int j = j0; j < rows; j += dj) {
            int k = j * cols;
            int y = j * step + half;
            int si = frame.offset + y * frame.stride + 3 * half;
            for (int i = 0; i < cols; i++, k++, si += 3 * step) {
                // NTSC luma, 16-bit fixed point (GrayConverter's weights)
                int v = (19595 * (d[si] & 0xFF) + 38470 * (d[si + 1] & 0xFF) + 7471 * (d[si + 2] & 0xFF) + 32768) >>> 16;
                int old = g[k] & 0xFF;
                g[k] = (byte) v;
                int diff = v - old;
                if ((diff > th || -diff > th) && !fresh && outside(i * step + half, y, now, nowN) && outside(i * step + half, y, before, beforeN)) {
                    changed++;
                    if (i < minX) minX = i;
                    if (i > maxX) maxX = i;
                    if (j < minY) minY = j;
                    if (j > maxY) maxY = j;
                }
            }
        }
        // This frame's hints become the row set's last; its old array is the next frame's scratch (no allocation once
        // the arrays hold as many hints).
        if (fresh) {
            for (int p = 0; p < phases; p++) { setHints[p] = now.clone(); setHintCount[p] = nowN; }
            scratchHints = now;
        } else {
            setHints[phase] = now;
            setHintCount[phase] = nowN;
            scratchHints = before;
        }
        phase = (phase + 1) % phases;
        return fresh || changed >= minCells;
    }

    /** The hints as (u, v, r) triples in {@code into}, or a larger array when it cannot hold them. */
    private static double[] copy(List<SearchHint> hints, double[] into) {
        int n = hints.size();
        double[] a = into.length >= 3 * n ? into : new double[3 * Math.max(n, 4)];
        for (int h = 0; h < n; h++) {
            SearchHint s = hints.get(h);
            a[3 * h] = s.u(); a[3 * h + 1] = s.v(); a[3 * h + 2] = s.radiusPx();
        }
        return a;
    }

    private boolean outside(int x, int y, double[] hints, int n) {
        for (int h = 0; h < n; h++) {
            double r = grow * hints[3 * h + 2] + step, dx = x - hints[3 * h], dy = y - hints[3 * h + 1];
            if (dx * dx + dy * dy <= r * r) return false;
        }
        return true;
    }

    private void resize(int w, int h) {
        width = w;
        height = h;
        step = Math.max(2, w / columns);
        cols = w / step;
        rows = h / step;
        grid = new byte[cols * rows];
        phase = 0;
        setHints = new double[phases][0];
        setHintCount = new int[phases];
    }

    /** Cells that changed outside the hints in the last frame compared. */
    public int changedCells() {
        return changed;
    }

    /** The cell side in pixels for the last frame's size. */
    public int step() {
        return step;
    }

    /**
     * The pixel box {x0, y0, x1, y1} (x1, y1 exclusive) of the cells that changed outside the hints in
     * the last frame; null when none did.
     */
    public int[] changedBox() {
        if (changed == 0) return null;
        return new int[] {minX * step, minY * step, Math.min(width, (maxX + 1) * step), Math.min(height, (maxY + 1) * step)};
    }
}

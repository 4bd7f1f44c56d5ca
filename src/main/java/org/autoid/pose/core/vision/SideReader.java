package org.autoid.pose.core.vision;

import org.autoid.pose.core.vision.image.GrayU8;

/**
 * Side identification (paper §4.6): the five cells are read at their centres, mapped through the
 * homography of the refined rectangle, and each reading is checked against its neighbours (a 3×3
 * pattern at ±0.25 module) — the paper's guard against reading across a cell edge. The light
 * start cell and the dark stop cell fix the direction; codes 000 and 111 are not sides
 * (marker.md).
 *
 * <p>Each cell is judged against its own level, halfway between the frame band beside it
 * (marker colour, y = ±1) and the quiet zone beyond (surround colour, y = ±2), so a shadow edge
 * or a gradient across the marker does not flip bits. A neighbour sample disagrees only when it
 * lies clearly (a quarter of the local contrast) on the other side of the level: blur softens
 * cell edges, but never moves a cell's centre across.
 */
public final class SideReader {
    /** A successful reading: side 1..6, whether the tentative axis had to be reversed, bits in reading order, worst margin in [0,1]. */
    public static final class Reading {
        int side;
        boolean reversed;
        final int[] bits = new int[5];
        double margin;

        public Reading(int side, boolean reversed, int[] bits, double margin) { set(side, reversed, bits, margin); }

        /** A reading to be filled by {@link #read(GrayU8, Homography, double, boolean, double, double, Reading)} (issue 16: one per caller, reused). */
        Reading() {}

        Reading set(int side, boolean reversed, int[] bits, double margin) {
            this.side = side; this.reversed = reversed; System.arraycopy(bits, 0, this.bits, 0, 5); this.margin = margin;
            return this;
        }

        public int side() { return side; }
        public boolean reversed() { return reversed; }
        /** The five cells in reading order (1 = marker colour); the reading's own array. */
        public int[] bits() { return bits; }
        public double margin() { return margin; }
    }

    private static final double[] OFF = {-0.25, 0, 0.25};
    private final double[] tmp = new double[2];
    /** Why the last reading failed, formatted only when asked for ({@link #lastFailure()}): a failed reading allocates nothing. */
    private final Reason failure = new Reason();
    // Per reading: the cells and their references (issue 16: the reader's own, not new arrays per call).
    private final int[] fgCell = new int[5], bitsRead = new int[5];
    private final double[] cellMean = new double[5], darkRef = new double[5], lightBeside = new double[5];
    private final boolean[] clippedCell = new boolean[5], overexposedCell = new boolean[5];

    /**
     * @param h           marker coordinates (modules, tentative axis) → image
     * @param minContrast least gray difference between frame band and quiet zone
     * @param light       whether the marker's foreground is light
     * @return the reading, or null with the reason left in {@link #lastFailure()}
     */
    public Reading read(GrayU8 g, Homography h, double minContrast, boolean light) {
        return read(g, h, minContrast, light, Double.NaN, Double.NaN, new Reading());
    }

    /** How much the dark-to-light ratio at a cell may exceed the print's before the cell counts as under glare. */
    static final double GLARE_RATIO = 0.15;
    private double printRatio = Double.NaN, printLight = Double.NaN;

    /**
     * As {@link #read(GrayU8, Homography, double, boolean)}, on guard against glare. Shading and
     * exposure multiply the light, so the ratio of the dark print to the light print stays what
     * the marker's edges measured ({@code darkLevel / lightLevel}); a specular highlight
     * <em>adds</em> light and lifts that ratio. A cell whose references on both sides of the window
     * show the ratio lifted by more than {@link #GLARE_RATIO} lies under glare and is unreadable:
     * what it shows may be the lamp, not the print. Pixels clipped at 255 (0) are evidence of
     * nothing: a reference reading one is replaced by its twin across the window, and the ends
     * of the frame band are judged only where they are not clipped.
     */
    public Reading read(GrayU8 g, Homography h, double minContrast, boolean light, double lightLevel, double darkLevel) {
        return read(g, h, minContrast, light, lightLevel, darkLevel, new Reading());
    }

    /** As {@link #read(GrayU8, Homography, double, boolean, double, double)}, into the caller's {@code out} (returned; null on failure, out then unchanged). */
    Reading read(GrayU8 g, Homography h, double minContrast, boolean light, double lightLevel, double darkLevel, Reading out) {
        this.clipHigh = lightLevel < 250; this.clipLow = darkLevel > 5;
        this.printRatio = lightLevel > 0 ? Math.max(0, darkLevel) / lightLevel : Double.NaN;
        this.printLight = lightLevel;
        this.printDark = darkLevel;
        failure.clear();
        int[] fgCell = this.fgCell;
        double worst = 1;
        double sign = light ? 1 : -1;
        double[] cellMean = this.cellMean, darkRef = this.darkRef, lightBeside = this.lightBeside;
        boolean[] clippedCell = this.clippedCell, overexposedCell = this.overexposedCell;
        if (ceilingGuard) sampleLightRows(g, h, light);
        for (int i = 0; i < 5; i++) {
            double x = -2 + i;
            double fg = reference(g, h, x, 1.0), bg = reference(g, h, x, 2.0);
            if (Double.isNaN(fg) || Double.isNaN(bg)) { failure.of("marker too near the image edge"); return null; }
            if (underGlare(g, h, x, light, false)) { failure.of("glare over cell %d (dark print lifted toward the light)").i(i); return null; }
            double contrast = sign * (fg - bg);
            if (contrast < minContrast) { failure.of("frame band beside cell %d has no contrast").i(i); return null; }
            double level = (fg + bg) / 2;
            double sum = 0, lo = 255, hi = 0;
            int clearlyFg = 0, clearlyBg = 0, clippedSamples = 0, ns = 0, cellClipped = 0;
            for (double dy : OFF)
                for (double dx : OFF) {
                    double v = clipHigh || clipLow || ceilingGuard ? atFlagged(g, h, x + dx, dy) : at(g, h, x + dx, dy);
                    if (Double.isNaN(v)) { failure.of("cell outside the image"); return null; }
                    boolean clippedNow = v >= Bilinear.CLIPPED;
                    if (clippedNow) { v -= Bilinear.CLIPPED; if ((clipHigh || clipLow) && nearClipping(v)) clippedSamples++; }
                    if (clippedNow && v > 127) cellClipped++;
                    lo = Math.min(lo, v); hi = Math.max(hi, v);
                    cellSamples[ns++] = clippedNow && v > 127 ? 255 : v;
                    double s = sign * (v - level) / (contrast / 2); // +1 = marker colour, -1 = surround
                    sum += s;
                    if (s > 0.25) clearlyFg++;
                    else if (s < -0.25) clearlyBg++;
                }
            // Clipped pixels in a cell are no reading of the print when glare is the cause: a clipped
            // cell that also falls off within itself (a lamp's spot on a dark cell), or whose
            // surround is lifted toward the light on a side.
            boolean overexposed = ceilingGuard && litBesideShadow(x);
            if (clippedSamples > 0 && !overexposed && ((hi - lo > 0.25 * contrast && (!ceilingGuard || !shadeBeside(x))) || underGlare(g, h, x, light, true))) {
                failure.of("cell %d saturated by glare").i(i);
                return null;
            }
            if (clearlyFg > 0 && clearlyBg > 0) {
                failure.of("cell %d not uniform (%d of 9 samples marker-coloured, %d surround-coloured)").i(i).i(clearlyFg).i(clearlyBg);
                return null;
            }
            double mean = sum / 9;
            if (Math.abs(mean) < 0.1) { failure.of("cell %d is neither light nor dark").i(i); return null; }
            fgCell[i] = mean > 0 ? 1 : 0;
            // A cell that reads the print's light: is it more light than the print can show here, or
            // is the dark print beside it lifted as no shading can lift it?
            if (ceilingGuard && (fgCell[i] == 1) == light) {
                double ceiling = lightCeiling(x), median = median9(cellSamples);
                if (median > ceiling * (1 + CEILING_GAIN) + CEILING_NOISE && !overexposed) {
                    failure.of("glare over cell %d (%.0f where the print's light beside it is at most %.0f)").i(i).d(median).d(ceiling);
                    return null;
                }
                // A lamp's spot on a dark cell: it rises above the print's light at its peak and falls off within the cell.
                if (cellClipped > 0 && hi > ceiling * (1 + CEILING_GAIN) + CEILING_NOISE && hi - lo > BUMP_SPREAD * contrast && !overexposed) {
                    failure.of("glare over cell %d (a spot: %.0f to %.0f where the print's light beside it is at most %.0f)").i(i).d(lo).d(hi).d(ceiling);
                    return null;
                }
                // The frame band beside the cell clipped on both sides, the cell well short of the print's light: lamp light on a dark cell.
                // With one side clipped only where the dark print on both sides is alike (no shadow edge between them).
                if ((bandClippedBothSides(x, light) || (bandClippedOneSide(x) && darkSidesAlike(x))) && !Double.isInfinite(ceiling)
                        && median < darkBeside(x) + SHORT_OF_LIGHT * (ceiling - darkBeside(x))) {
                    failure.of("glare over cell %d (%.0f, short of the print's light %.0f beside a clipped frame band)").i(i).d(median).d(ceiling);
                    return null;
                }
                // Beside a clipped frame band, a cell reading the print's light only faintly is lamp light on a dark cell.
                if (bandClippedBothSides(x, light) && Math.abs(mean) < FAINT) {
                    failure.of("glare over cell %d (only %.2f of the way to the print's light beside a clipped frame band)").i(i).d((1 + Math.abs(mean)) / 2);
                    return null;
                }
                // Beside a frame band clipped on one side, a light reading that falls off within the cell is a spot's flank.
                if (bandClippedOneSide(x) && hi - lo > FLANK_SPREAD * contrast && darkSidesAlike(x) && !overexposed) {
                    failure.of("glare over cell %d (%.0f to %.0f within the cell beside a clipped frame band)").i(i).d(lo).d(hi);
                    return null;
                }
                double lift = darkLift(x);
                if (lift > DARK_LIFT_NOISE + DARK_LIFT_CONTRAST * contrast) {
                    failure.of("glare over cell %d (the dark print beside it lifted by %.0f where the print's light beside it is at most %.0f)").i(i).d(lift).d(ceiling);
                    return null;
                }
            }
            worst = Math.min(worst, Math.abs(mean));
            cellMean[i] = level + sign * mean * contrast / 2;
            darkRef[i] = light ? bg : fg;
            lightBeside[i] = clipHigh || clipLow ? lightBeside(g, h, x, light) : 255;
            clippedCell[i] = clippedSamples > 0;
            overexposedCell[i] = overexposed;
        }
        // A cell clipped at 255 where another cell of the same marker shows the print's light
        // unclipped, and the dark print beside both says the light on them is alike (so neither a
        // gradient nor a shadow explains the difference), is lit by the lamp, not printed light.
        for (int i = 0; i < 5; i++) {
            if (!clippedCell[i] || overexposedCell[i] || (fgCell[i] == 1) != light) continue;
            for (int j = 0; j < 5; j++) {
                // Cell j must show the print's light as the edges measured it: not in a shadow itself.
                if (j == i || clippedCell[j] || (fgCell[j] == 1) != light || darkRef[j] < 4 || !(cellMean[j] >= 0.85 * printLight)) continue;
                // More light on cell i than on j (a shadow or gradient between them) explains its clipping
                // only if the print's light right beside cell i is clipped too.
                double illum = darkRef[i] / darkRef[j];
                if (Math.abs(illum - 1) > 0.25 && lightBeside[i] >= 250) continue;
                double expected = Math.abs(illum - 1) > 0.25 ? lightBeside[i] : cellMean[j] * illum;
                if (expected < 240) { failure.of("cell %d saturated by glare (cell %d shows the print's light at %d)").i(i).i(j).i(Math.round(cellMean[j])); return null; }
            }
        }
        // Ends of the frame band, beyond the start and stop cells, must be marker-coloured. Glare that
        // saturates one end leaves it unjudged; the other end must then pass.
        int judged = 0;
        for (int end = -1; end <= 1; end += 2) {
            double v = at(g, h, 3.0 * end, 0), bg = at(g, h, 4.0 * end, 0);
            // The dark side clipped at 255 (the quiet zone of a light marker, the band of a dark one) is glare.
            if (clippedHigh(g, h, (light ? 4.0 : 3.0) * end, 0)) continue;
            // So is the dark side lifted well above the print's dark (shading multiplies it by 1.5 at most): a lamp beside that end
            // (n12h), or an unclipped halo beyond it that leaves the light side at the print's light or above (n12r).
            if (endLifted(light ? bg : v) || haloAtEnd(g, h, end, light)) continue;
            if (Double.isNaN(v) || Double.isNaN(bg) || sign * (v - bg) < minContrast) { failure.of(end < 0 ? "frame band broken at the start end" : "frame band broken at the stop end"); return null; }
            judged++;
        }
        if (judged == 0) { failure.of("frame band saturated (glare) at both ends"); return null; }
        boolean reversed;
        if (fgCell[0] == 1 && fgCell[4] == 0) reversed = false;
        else if (fgCell[0] == 0 && fgCell[4] == 1) reversed = true;
        else { failure.of("no light start cell and dark stop cell at opposite ends"); return null; }
        int[] bits = bitsRead;
        for (int i = 0; i < 5; i++) bits[i] = reversed ? fgCell[4 - i] : fgCell[i];
        int side = bits[1] * 4 + bits[2] * 2 + bits[3];
        if (side == 0 || side == 7) { failure.of("code %d%d%d is not a side").i(bits[1]).i(bits[2]).i(bits[3]); return null; }
        return out.set(side, reversed, bits, Math.min(1, worst));
    }

    /**
     * Whether the next readings check each light-reading cell against the light ceiling (the frame
     * shows clipped pixels): see {@link #lightCeiling}.
     */
    /**
     * Whether a shadow reaches the surround of cell column x: a dark reference there (x − 1 … x + 1,
     * both sides) below {@link #SHADE} of the marker's median dark reference. A lamp's spot only
     * lifts the dark print; a shadow band's edge crossing a clipped light cell is what splits it.
     */
    private boolean shadeBeside(double x) {
        double[] all = shadeAll;
        int n = 0;
        for (int r = 0; r < 2; r++) for (int j = 0; j < darkN; j++) all[n++] = darkRow[r][j];
        java.util.Arrays.sort(all, 0, n);
        double median = all[n / 2];
        int idx = (int) Math.round((x - darkX0) / 0.5);
        for (int r = 0; r < 2; r++)
            for (int j = Math.max(0, idx - 2); j <= Math.min(darkN - 1, idx + 2); j++)
                if (darkRow[r][j] < SHADE * median) return true;
        return false;
    }
    static final double SHADE = 0.85;
    private final double[] shadeAll = new double[2 * 17];

    public void ceilingGuard(boolean on) { ceilingGuard = on; }
    private boolean ceilingGuard;

    /** Margins over the ceiling: a gradient along a module or two (2.5 %) and noise (2 grey levels; the median of nine samples). */
    static final double CEILING_GAIN = 0.025, CEILING_NOISE = 2;
    /** How far the dark print beside a cell may stand above the darker end of its row, times 1.1 for a gradient along the marker: noise plus 4 % of the contrast. */
    static final double DARK_LIFT_NOISE = 6, DARK_LIFT_CONTRAST = 0.12;
    private final double[] cellSamples = new double[9], nine = new double[9];
    private final double[][] darkRow = new double[2][17];
    private int darkN;
    private double darkX0;

    static final double BUMP_SPREAD = 0.25, SHORT_OF_LIGHT = 0.8;
    /** The dark print's brighter side at cell column x (mean of three samples). */
    private double darkBeside(double x) {
        int idx = (int) Math.round((x - darkX0) / 0.5);
        double best = 0;
        for (int r = 0; r < 2; r++) best = Math.max(best, (darkRow[r][idx - 1] + darkRow[r][idx] + darkRow[r][idx + 1]) / 3);
        return best;
    }

    static final double FAINT = 0.5, FLANK_SPREAD = 0.45;

    /** Whether the dark print on both sides of cell column x is alike (within 20 %): no shadow edge between them. */
    private boolean darkSidesAlike(double x) {
        int idx = (int) Math.round((x - darkX0) / 0.5);
        double a = (darkRow[0][idx - 1] + darkRow[0][idx] + darkRow[0][idx + 1]) / 3, b = (darkRow[1][idx - 1] + darkRow[1][idx] + darkRow[1][idx + 1]) / 3;
        return Math.max(a, b) <= 1.2 * Math.min(a, b) + 2;
    }

    private boolean bandClippedOneSide(double x) {
        int idx = (int) Math.round((x - rowX0) / 0.5);
        return Double.isNaN(lightRow[0][idx]) || Double.isNaN(lightRow[1][idx]);
    }

    /** Whether the light references at cell column x (frame band of a light marker, quiet zone of a dark one) are clipped on both sides of the window. */
    private boolean bandClippedBothSides(double x, boolean light) {
        int idx = (int) Math.round((x - rowX0) / 0.5);
        return Double.isNaN(lightRow[0][idx]) && Double.isNaN(lightRow[1][idx]);
    }


    private double median9(double[] v) {
        System.arraycopy(v, 0, nine, 0, 9);
        java.util.Arrays.sort(nine);
        return nine[4];
    }

    /**
     * How far the dark print's references beside cell column x (mean of three, half a module
     * apart) stand above what shading allows: the larger end of their row (mean of its two
     * outermost samples) times 1.1 (a gradient along the marker); the larger of the two rows. A
     * gradient and a shadow band never make a line's interior lighter than both its ends; a lamp's
     * spot does. A clipped dark reference counts as lifted to 255.
     */
    private double darkLift(double x) {
        int idx = (int) Math.round((x - darkX0) / 0.5);
        double product = 1;
        for (int r = 0; r < 2; r++) {
            double[] row = darkRow[r];
            double ends = Math.max((row[0] + row[1]) / 2, (row[darkN - 1] + row[darkN - 2]) / 2);
            double here = (row[idx - 1] + row[idx] + row[idx + 1]) / 3;
            product *= Math.max(0, here - 1.1 * ends);
        }
        return Math.sqrt(product);
    }
    /** Rows of the print's light references: two, sampled every half module; value, NaN = clipped or outside the image. */
    private final double[][] lightRow = new double[2][17];
    private final double[] loop = new double[48];
    private int loopN, ends;
    private boolean darkFlat;
    /** Most the dark print may vary over the marker (quarter rows' means) for the light to count as free of shadow edges. */
    static final double FLAT_DARK = 1.15;

    /** Whether the dark references' quarter-row means all lie within {@link #FLAT_DARK} of each other: no shadow edge across the marker. */
    private boolean darkRowsFlat() {
        double lo = Double.POSITIVE_INFINITY, hi = 0;
        for (int r = 0; r < 2; r++)
            for (int part = 0; part < 4; part++) {
                int j0 = part * darkN / 4, j1 = (part + 1) * darkN / 4;
                double sum = 0;
                for (int j = j0; j < j1; j++) sum += darkRow[r][j];
                double m = sum / (j1 - j0);
                lo = Math.min(lo, m); hi = Math.max(hi, m);
            }
        return lo > 0 && hi <= FLAT_DARK * lo;
    }

    /** A flagged sample reading a pixel at 255 as NaN (evidence of nothing); one flagged only for a pixel at 0 keeps its value. */
    private static double clippedAsNaN(double v) { return v >= Bilinear.CLIPPED ? (v - Bilinear.CLIPPED > 127 ? Double.NaN : v - Bilinear.CLIPPED) : v; }
    private double rowX0;
    private int rowN;

    private void sampleLightRows(GrayU8 g, Homography h, boolean light) {
        // Light marker: the frame band's centre lines y = ±1 (x -3..3); dark marker: the quiet zone's, y = ±2 (x -4..4).
        double y = light ? 1.0 : 2.0;
        rowX0 = light ? -3 : -4;
        rowN = light ? 13 : 17;
        for (int r = 0; r < 2; r++)
            for (int j = 0; j < rowN; j++) {
                double v = atFlagged(g, h, rowX0 + 0.5 * j, r == 0 ? -y : y);
                lightRow[r][j] = clippedAsNaN(v);
            }
        // The same references as one loop round the marker (row y = -y, end x = +x, row y = +y backwards,
        // end x = -x): a run clipped to a row's end continues round the corner.
        ends = (int) Math.round(2 * y / 0.5) - 1;
        loopN = 2 * rowN + 2 * ends;
        int k = 0;
        for (int j = 0; j < rowN; j++) loop[k++] = lightRow[0][j];
        for (int e = 1; e <= ends; e++) loop[k++] = clippedAsNaN(atFlagged(g, h, -rowX0, -y + 0.5 * e));
        for (int j = rowN - 1; j >= 0; j--) loop[k++] = lightRow[1][j];
        for (int e = 1; e <= ends; e++) loop[k++] = clippedAsNaN(atFlagged(g, h, rowX0, y - 0.5 * e));
        double yd = light ? 2.0 : 1.0;
        darkX0 = light ? -4 : -3;
        darkN = light ? 17 : 13;
        for (int r = 0; r < 2; r++)
            for (int j = 0; j < darkN; j++) {
                double v = atFlagged(g, h, darkX0 + 0.5 * j, r == 0 ? -yd : yd);
                darkRow[r][j] = Double.isNaN(v) ? 0 : v >= Bilinear.CLIPPED ? (v - Bilinear.CLIPPED > 127 ? 255 : v - Bilinear.CLIPPED) : v;
            }
        darkFlat = darkRowsFlat();
        shadow.find(darkRow, darkN);
    }

    private final ShadowStep shadow = new ShadowStep();
    private final double[] shadedLight = new double[17];

    /**
     * Issue 12 (p12): whether cell column x lies on the lit side of a shadow edge the dark print
     * shows ({@link ShadowStep}), with the light the shaded print shows beside it, times the dark
     * print's step, reaching clipping: then a clipped light cell there is the print overexposed,
     * and the glare rules that compare it with the shaded references do not apply.
     */
    private boolean litBesideShadow(double x) {
        if (!shadowWaiver) return false;
        int idx = (int) Math.round((x - darkX0) / 0.5);
        double best = 0;
        for (int r = 0; r < 2; r++) {
            if (!shadow.stepped(r) || !shadow.litAt(r, idx)) continue;
            int n = 0;
            for (int j = 0; j < rowN; j++) {
                double v = lightRow[r][j];
                int dj = (int) Math.round((rowX0 + 0.5 * j - darkX0) / 0.5);
                if (!Double.isNaN(v) && shadow.nearShade(r, dj)) shadedLight[n++] = v;
            }
            if (n == 0) continue;
            double least = Double.POSITIVE_INFINITY;
            for (int j = 0; j < n; j++) least = Math.min(least, shadedLight[j]);
            double lit = least * shadow.ratio(r);
            // Shading scales the light print by the dark print's step: where it is unclipped on the lit side it must show it.
            if (!litAgrees(lightRow[r], r, lit)) continue;
            best = Math.max(best, lit);
        }
        if (shadow.litRow() >= 0) {
            double least = Double.POSITIVE_INFINITY;
            for (int j = 0; j < rowN; j++) if (!Double.isNaN(lightRow[1 - shadow.litRow()][j])) least = Math.min(least, lightRow[1 - shadow.litRow()][j]);
            double lit = least * shadow.rowsRatio();
            // The lit row's light print mostly lit as the step predicts (the edge may cross it near an end).
            int litRefs = 0;
            for (int j = 0; j < rowN; j++) {
                double v = lightRow[shadow.litRow()][j];
                if (Double.isNaN(v) || v >= Math.min(ShadowStep.CLIPPING_EXPLAINED, LIT_AGREES * lit)) litRefs++;
            }
            if (least < 255 && 2 * litRefs >= rowN) best = Math.max(best, lit);
        }
        return best >= ShadowStep.CLIPPING_EXPLAINED;
    }
    /**
     * Whether the light references of row r are lit where the dark print's lit run reaches the
     * row's end: clipped, or at least {@link #LIT_AGREES} of the light the step predicts there
     * (capped at {@link ShadowStep#CLIPPING_EXPLAINED}). Shading scales the light print with the
     * dark; a lamp's spot lifting the dark print near a row's end leaves the light print there
     * at its plain level. At the row's end only: an oblique edge crosses the light references,
     * half a module nearer the axis, elsewhere than the dark ones.
     */
    private boolean litAgrees(double[] lights, int r, double lit) {
        double least = Math.min(ShadowStep.CLIPPING_EXPLAINED, LIT_AGREES * lit);
        if (shadow.litLeft(r) && !Double.isNaN(lights[0]) && lights[0] < least) return false;
        if (shadow.litRight(r) && !Double.isNaN(lights[rowN - 1]) && lights[rowN - 1] < least) return false;
        return true;
    }
    static final double LIT_AGREES = 0.85;

    /** Whether the next readings may waive glare rules for overexposed print beside a shadow edge (off for rectangles guessed from three edges). */
    public void shadowWaiver(boolean on) { shadowWaiver = on; }
    private boolean shadowWaiver = true;


    /**
     * The most light the print can show at cell column x: on each row of light references, the
     * nearest unclipped reference on either side of the column (one module further out, past the
     * tail of a lamp's spot, where there is one), the larger of the two; the larger of the two
     * rows. Shading, a lighting gradient and a shadow band only multiply the light, and along a
     * straight line a linear gradient times one band is never higher inside an interval than at
     * both its ends: light above that ceiling was added (a lamp's spot). A row clipped to its end
     * on either side bounds nothing (clipped pixels are evidence of nothing): the ceiling is then
     * infinite, so uniformly overexposed paper is not glare.
     */
    private double lightCeiling(double x) {
        int idx = (int) Math.round((x - rowX0) / 0.5);
        double best = Double.NEGATIVE_INFINITY;
        for (int r = 0; r < 2; r++) {
            int p = r == 0 ? idx : rowN + ends + (rowN - 1 - idx);
            // Round a corner only where the dark print says no shadow edge crosses the marker: a
            // straight edge can cut a lit corner off with both ends of the run in its shade.
            int lo = r == 0 ? 0 : rowN + ends, hi = lo + rowN - 1;
            double fwd = bracket(p, 1, lo, hi), back = bracket(p, -1, lo, hi);
            if (Double.isNaN(fwd) || Double.isNaN(back)) return Double.POSITIVE_INFINITY;
            best = Math.max(best, Math.max(fwd, back));
        }
        return best;
    }

    /**
     * From loop position p in direction dir: the first unclipped reference, or the one a module
     * beyond it if that is unclipped too; NaN if the whole loop is clipped. Past a corner of the
     * marker (positions outside lo..hi) only where the dark print says no shadow edge cuts that
     * corner off: a straight shadow edge can leave a lit corner with both ends of the run in its
     * shade, and then the dark print at the corner stands {@link #CORNER_DARK} above the dark print
     * where the run ends (a lamp's spot lifts the dark print near itself, not out at the corner).
     */
    private double bracket(int p, int dir, int lo, int hi) {
        double cornerDark = 0;
        boolean rounded = false;
        for (int k = 0; k < loopN; k++) {
            int q = Math.floorMod(p + dir * k, loopN);
            if (q < lo || q > hi) {
                if (!rounded) cornerDark = Math.max(darkNear(q > hi ? Math.floorMod(hi, loopN) : lo, true), 0);
                rounded = true;
            }
            if (Double.isNaN(loop[q])) continue;
            if (rounded && !darkFlat && cornerDark > CORNER_DARK * darkNear(q, false) + 3) return Double.NaN;
            double beyond = loop[Math.floorMod(q + 2 * dir, loopN)];
            return Double.isNaN(beyond) ? loop[q] : beyond;
        }
        return Double.NaN;
    }
    static final double CORNER_DARK = 1.12;

    /**
     * The dark print beside loop position q (mean of three dark references on the row of its side,
     * at its x); with {@code corner}, out at the end of that row nearest q.
     */
    private double darkNear(int q, boolean corner) {
        double x;
        int side;
        if (q < rowN) { x = rowX0 + 0.5 * q; side = 0; }
        else if (q < rowN + ends) { x = -rowX0; side = q - rowN + 1 <= ends / 2 ? 0 : 1; }
        else if (q < 2 * rowN + ends) { x = rowX0 + 0.5 * (rowN - 1 - (q - rowN - ends)); side = 1; }
        else { x = rowX0; side = q - 2 * rowN - ends + 1 <= ends / 2 ? 1 : 0; }
        if (corner) x = x < 0 ? darkX0 : -darkX0;
        int idx = (int) Math.round((Math.max(darkX0, Math.min(-darkX0, x)) - darkX0) / 0.5);
        idx = Math.max(1, Math.min(darkN - 2, idx));
        return (darkRow[side][idx - 1] + darkRow[side][idx] + darkRow[side][idx + 1]) / 3;
    }

    private double at(GrayU8 g, Homography h, double mx, double my) {
        h.map(mx, my, tmp);
        return Bilinear.sample(g, tmp[0], tmp[1]);
    }

    private boolean clipHigh, clipLow;

    /** Mean of the samples at (x, ±y), or the one of them that reads no clipped pixel; NaN outside the image. */
    private double reference(GrayU8 g, Homography h, double x, double y) {
        if (!clipHigh && !clipLow) return (at(g, h, x, y) + at(g, h, x, -y)) / 2;
        double a = atFlagged(g, h, x, y), b = atFlagged(g, h, x, -y);
        if (Double.isNaN(a) || Double.isNaN(b)) return Double.NaN;
        boolean ca = a >= Bilinear.CLIPPED && (clipHigh || clipLow), cb = b >= Bilinear.CLIPPED && (clipHigh || clipLow);
        if (a >= Bilinear.CLIPPED) a -= Bilinear.CLIPPED;
        if (b >= Bilinear.CLIPPED) b -= Bilinear.CLIPPED;
        return ca == cb ? (a + b) / 2 : ca ? b : a;
    }

    private double atFlagged(GrayU8 g, Homography h, double mx, double my) {
        h.map(mx, my, tmp);
        return Bilinear.sampleFlagged(g, tmp[0], tmp[1]);
    }

    /** The brightest unclipped reading of the print's light beside cell column x (frame band of a light marker, quiet zone of a dark one); 255 if both are clipped. */
    private double lightBeside(GrayU8 g, Homography h, double x, boolean light) {
        double y = light ? 1.0 : 2.0, best = -1;
        for (int side = -1; side <= 1; side += 2) {
            double v = atFlagged(g, h, x, side * y);
            if (!(v >= Bilinear.CLIPPED)) best = Math.max(best, v);
        }
        return best < 0 ? 255 : best;
    }

    /**
     * Glare at cell column x: on each side of the window (y = ±1 frame band, y = ±2 quiet zone)
     * the dark-to-light ratio is lifted above the print's. One clean side clears the cell (a
     * highlight beside the marker lifts one side only), unless the cell itself reads clipped
     * pixels ({@code eitherSide}): then one lifted side suffices.
     */
    private boolean underGlare(GrayU8 g, Homography h, double x, boolean light, boolean eitherSide) {
        if (Double.isNaN(printRatio)) return false;
        int lifted = 0;
        for (int side = -1; side <= 1; side += 2) {
            double band = at(g, h, x, side), zone = at(g, h, x, 2.0 * side);
            double lt = light ? band : zone, dk = light ? zone : band;
            if (lt > 0 && dk / lt > printRatio + GLARE_RATIO) lifted++;
        }
        return eitherSide ? lifted > 0 : lifted == 2;
    }

    /** How far above the print's dark (fraction of its contrast) the dark side of a frame band end may read before it counts as lamp-lit. */
    static final double END_LIFT = 0.35;

    /** Whether a dark-side sample at a frame band end reads lifted by glare (only with the print's levels known: glare in view). */
    private boolean endLifted(double dark) {
        if (Double.isNaN(printRatio) || !(printLight > 0)) return false;
        double printDark = printRatio * printLight;
        return dark > printDark + END_LIFT * (printLight - printDark);
    }

    /**
     * Issue 12 (n12r): a highlight's halo beyond an end of the marker, unclipped. It lifts the dark
     * side there (the quiet zone of a light marker, the band of a dark one) toward the light, so
     * the band's contrast is gone, but the light side still reads the print's light (a light
     * marker's band), or more (a dark marker's quiet zone, lit above the print's light by the lamp):
     * the end is left unjudged like a clipped one, and the other end must pass. A band merely
     * misplaced by a module reads the quiet zone's plain colour there, and stays judged.
     */
    private boolean haloAtEnd(GrayU8 g, Homography h, int end, boolean light) {
        if (Double.isNaN(printRatio) || Double.isNaN(printDark)) return false;
        double band = at(g, h, 3.0 * end, 0), zone = at(g, h, 4.0 * end, 0);
        double lt = light ? band : zone, dk = light ? zone : band, contrast = printLight - printDark;
        if (!(lt > 0) || !(dk / lt > printRatio + GLARE_RATIO) || !(contrast > 0)) return false;
        return light ? lt >= printDark + HALO_LIGHT * contrast : lt >= printLight + HALO_LIFT * contrast;
    }
    private double printDark = Double.NaN;

    /**
     * Issue 12 (n12r): a sample counts as clipped for the first glare guard only where it reads
     * near clipping itself. Noise and JPEG put single pixels at 255 on an overexposed light print
     * (real-light: white 230 under a gradient); one such pixel among the four a sample blends,
     * with the sample at 225–240, is no saturated cell.
     */
    private static boolean nearClipping(double v) { return v >= NEAR_CLIP_HIGH || v <= 255 - NEAR_CLIP_HIGH; }
    static final double NEAR_CLIP_HIGH = 245;
    static final double HALO_LIGHT = 0.75, HALO_LIFT = 0.15;

    private boolean clippedHigh(GrayU8 g, Homography h, double mx, double my) {
        h.map(mx, my, tmp);
        return Bilinear.clipped(g, tmp[0], tmp[1], true, false);
    }

    private boolean clippedAt(GrayU8 g, Homography h, double mx, double my) {
        if (!clipHigh && !clipLow) return false;
        h.map(mx, my, tmp);
        return Bilinear.clipped(g, tmp[0], tmp[1], clipHigh, clipLow);
    }

    /** Why the last reading failed (formatted here, when asked for), or null. */
    public String lastFailure() { return failure.format(); }

    /** The last failure's reason itself (not formatted; valid until the next reading): for a caller that keeps it lazily. */
    Reason lastReason() { return failure; }

    /** Whether the last reading failed because of glare (clipped or lamp-lifted cells): no other reading of these cells is to be trusted. */
    public boolean lastFailureIsGlare() { return failure.mentions("glare"); }

    /** Whether the last reading failed on the light ceiling's rules (every one says "glare over cell i (…)"): a cell lit beyond what the print can show. */
    public boolean lastFailureIsCeiling() { return failure.startsWith("glare over cell"); }
}

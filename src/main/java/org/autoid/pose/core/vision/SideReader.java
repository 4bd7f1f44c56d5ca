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
    public record Reading(int side, boolean reversed, int[] bits, double margin) {}

    private static final double[] OFF = {-0.25, 0, 0.25};
    private final double[] tmp = new double[2];
    private String failure;

    /**
     * @param h           marker coordinates (modules, tentative axis) → image
     * @param minContrast least gray difference between frame band and quiet zone
     * @param light       whether the marker's foreground is light
     * @return the reading, or null with the reason left in {@link #lastFailure()}
     */
    public Reading read(GrayU8 g, Homography h, double minContrast, boolean light) {
        return read(g, h, minContrast, light, false, false);
    }

    /**
     * As {@link #read(GrayU8, Homography, double, boolean)}; with {@code clipHigh} ({@code clipLow})
     * a pixel at 255 (0) is no evidence: glare that saturates the sensor says nothing about the
     * print beneath. A frame band or quiet-zone reference reading one is replaced by its twin on the
     * other side of the window; a cell sample reading one makes the cell unreadable. The caller
     * sets them when the print itself is not clipped (its light level below 255, its dark above 0).
     */
    public Reading read(GrayU8 g, Homography h, double minContrast, boolean light, boolean clipHigh, boolean clipLow) {
        this.clipHigh = clipHigh; this.clipLow = clipLow;
        failure = null;
        int[] fgCell = new int[5];
        double worst = 1;
        double sign = light ? 1 : -1;
        for (int i = 0; i < 5; i++) {
            double x = -2 + i;
            double fg = reference(g, h, x, 1.0), bg = reference(g, h, x, 2.0);
            if (fg == SATURATED || bg == SATURATED) { failure = (fg == SATURATED ? "frame band" : "quiet zone") + " beside cell " + i + " saturated (glare)"; return null; }
            if (Double.isNaN(fg) || Double.isNaN(bg)) { failure = "marker too near the image edge"; return null; }
            double contrast = sign * (fg - bg);
            if (contrast < minContrast) { failure = "frame band beside cell " + i + " has no contrast"; return null; }
            double level = (fg + bg) / 2;
            double sum = 0;
            int clearlyFg = 0, clearlyBg = 0;
            for (double dy : OFF)
                for (double dx : OFF) {
                    double v = at(g, h, x + dx, dy);
                    if (Double.isNaN(v)) { failure = "cell outside the image"; return null; }
                    if (clippedAt(g, h, x + dx, dy)) { failure = "cell " + i + " saturated (glare)"; return null; }
                    double s = sign * (v - level) / (contrast / 2); // +1 = marker colour, -1 = surround
                    sum += s;
                    if (s > 0.25) clearlyFg++;
                    else if (s < -0.25) clearlyBg++;
                }
            if (clearlyFg > 0 && clearlyBg > 0) {
                failure = "cell " + i + " not uniform (" + clearlyFg + " of 9 samples marker-coloured, " + clearlyBg + " surround-coloured)";
                return null;
            }
            double mean = sum / 9;
            if (Math.abs(mean) < 0.1) { failure = "cell " + i + " is neither light nor dark"; return null; }
            fgCell[i] = mean > 0 ? 1 : 0;
            worst = Math.min(worst, Math.abs(mean));
        }
        // Ends of the frame band, beyond the start and stop cells, must be marker-coloured. Glare that
        // saturates one end leaves it unjudged; the other end must then pass.
        int judged = 0;
        for (int end = -1; end <= 1; end += 2) {
            double v = at(g, h, 3.0 * end, 0), bg = at(g, h, 4.0 * end, 0);
            if (clippedAt(g, h, 3.0 * end, 0) || clippedAt(g, h, 4.0 * end, 0)) continue;
            if (Double.isNaN(v) || Double.isNaN(bg) || sign * (v - bg) < minContrast) { failure = "frame band broken at the " + (end < 0 ? "start" : "stop") + " end"; return null; }
            judged++;
        }
        if (judged == 0) { failure = "frame band saturated (glare) at both ends"; return null; }
        boolean reversed;
        if (fgCell[0] == 1 && fgCell[4] == 0) reversed = false;
        else if (fgCell[0] == 0 && fgCell[4] == 1) reversed = true;
        else { failure = "no light start cell and dark stop cell at opposite ends"; return null; }
        int[] bits = new int[5];
        for (int i = 0; i < 5; i++) bits[i] = reversed ? fgCell[4 - i] : fgCell[i];
        int side = bits[1] * 4 + bits[2] * 2 + bits[3];
        if (side == 0 || side == 7) { failure = "code " + bits[1] + bits[2] + bits[3] + " is not a side"; return null; }
        return new Reading(side, reversed, bits, Math.min(1, worst));
    }

    private double at(GrayU8 g, Homography h, double mx, double my) {
        h.map(mx, my, tmp);
        return Bilinear.sample(g, tmp[0], tmp[1]);
    }

    private static final double SATURATED = -1;
    private boolean clipHigh, clipLow;

    /** Mean of the samples at (x, ±y) that read no clipped pixel; {@link #SATURATED} if both do, NaN outside the image. */
    private double reference(GrayU8 g, Homography h, double x, double y) {
        double a = at(g, h, x, y), b = at(g, h, x, -y);
        if (Double.isNaN(a) || Double.isNaN(b)) return Double.NaN;
        boolean ca = clippedAt(g, h, x, y), cb = clippedAt(g, h, x, -y);
        if (ca && cb) return SATURATED;
        return ca ? b : cb ? a : (a + b) / 2;
    }

    private boolean clippedAt(GrayU8 g, Homography h, double mx, double my) {
        if (!clipHigh && !clipLow) return false;
        h.map(mx, my, tmp);
        return Bilinear.clipped(g, tmp[0], tmp[1], clipHigh, clipLow);
    }

    public String lastFailure() { return failure; }
}

package org.autoid.pose.core.vision;

import org.autoid.pose.core.vision.image.GrayU8;

/**
 * Side identification (paper §4.6): the five cells are read at their centres, mapped through the
 * homography of the refined rectangle, and each reading is checked against its neighbours (a 3×3
 * pattern at ±0.25 module) — the paper's guard against reading across a cell edge. The light
 * start cell and the dark stop cell fix the direction; codes 000 and 111 are not sides
 * (marker.md). The frame band is checked too, so a light blob with dark spots is not a marker.
 */
public final class SideReader {
    /** A successful reading: side 1..6, whether the tentative axis had to be reversed, bits in reading order, worst margin in [0,1]. */
    public record Reading(int side, boolean reversed, int[] bits, double margin) {}

    private static final double[] OFF = {-0.25, 0, 0.25};
    private final double[] tmp = new double[2];

    /**
     * @param h     marker coordinates (modules, tentative axis) → image
     * @param level gray level halfway between marker and surround
     * @param light whether the marker's foreground is light
     * @return the reading, or null with the reason left in {@link #lastFailure()}
     */
    public Reading read(GrayU8 g, Homography h, double level, double contrast, boolean light) {
        failure = null;
        int[] fgCell = new int[5];
        double worst = 1;
        for (int i = 0; i < 5; i++) {
            int fg = 0, bg = 0;
            for (double dy : OFF)
                for (double dx : OFF) {
                    h.map(-2 + i + dx, dy, tmp);
                    double v = Bilinear.sample(g, tmp[0], tmp[1]);
                    if (Double.isNaN(v)) { failure = "cell outside the image"; return null; }
                    boolean isFg = light ? v > level : v < level;
                    if (isFg) fg++; else bg++;
                    worst = Math.min(worst, Math.abs(v - level) / (contrast / 2));
                }
            if (fg != 0 && bg != 0) { failure = "cell " + i + " not uniform (" + fg + " of 9 samples light)"; return null; }
            fgCell[i] = fg > 0 ? 1 : 0;
        }
        // Frame band: light all round the window.
        double[][] frame = {{-3, -1}, {-1.5, -1}, {0, -1}, {1.5, -1}, {3, -1}, {-3, 1}, {-1.5, 1}, {0, 1}, {1.5, 1}, {3, 1}, {-3, 0}, {3, 0}};
        for (double[] f : frame) {
            h.map(f[0], f[1], tmp);
            double v = Bilinear.sample(g, tmp[0], tmp[1]);
            if (Double.isNaN(v) || (light ? v <= level : v >= level)) { failure = "frame band broken"; return null; }
            worst = Math.min(worst, Math.abs(v - level) / (contrast / 2));
        }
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

    private String failure;

    public String lastFailure() { return failure; }
}

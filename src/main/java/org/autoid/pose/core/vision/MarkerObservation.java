package org.autoid.pose.core.vision;

import java.util.Arrays;
import java.util.Locale;

/**
 * One side marker found in a frame, in raw (distorted) image pixels.
 *
 * @param side         side number 1..6 read from the cells
 * @param u            image x of the marker centre (the refined rectangle's diagonals' intersection)
 * @param v            image y of the marker centre (rows grow downward)
 * @param angleImgDeg  direction of the marker's reading axis (start → stop cell), counter-clockwise
 *                     on screen from the image's +u axis, in [0, 360)
 * @param corners      outer corners (u, v pairs) of marker points (-3.5,-1.5), (3.5,-1.5), (3.5,1.5), (-3.5,1.5)
 *                     in modules, in reading orientation
 * @param modulePx     mean module size in pixels
 * @param quality      0..1: cell margin × shape agreement × edge fit
 * @param polarity     LIGHT or DARK: how it was printed
 * @param threshold    how the binary image it was found in was made
 * @param bits         the five cells in reading order (1 = marker colour)
 * @param edgeRmsPx    RMS distance of the edge points from the fitted lines
 */
public record MarkerObservation(int side, double u, double v, double angleImgDeg, double[] corners, double modulePx,
                                double quality, Polarity polarity, ThresholdSelector.Method threshold, int[] bits,
                                double edgeRmsPx) {
    public MarkerObservation {
        corners = corners.clone();
        bits = bits.clone();
    }

    @Override public double[] corners() { return corners.clone(); }
    @Override public int[] bits() { return bits.clone(); }

    /** Corner coordinate {@code i} (0..7: u0, v0, u1, v1, …) without the copy {@link #corners()} makes: for per-frame loops (issue 16). */
    public double corner(int i) { return corners[i]; }

    /** Cell {@code i}'s bit (0..4, reading order) without the copy {@link #bits()} makes. */
    public int bit(int i) { return bits[i]; }

    /** Marker point (modules, reading frame) → image, through the corners' homography. */
    public double[] toImage(double mx, double my) {
        Homography h = Homography.fit(MarkerCorners.OUTER, corners);
        double[] out = new double[2];
        if (h != null) h.map(mx, my, out);
        return out;
    }

    @Override
    public String toString() {
        return String.format(Locale.ROOT, "Marker[side=%d u=%.2f v=%.2f angle=%.2f° module=%.2fpx q=%.2f %s %s corners=%s]",
                side, u, v, angleImgDeg, modulePx, quality, polarity, threshold, Arrays.toString(corners));
    }
}

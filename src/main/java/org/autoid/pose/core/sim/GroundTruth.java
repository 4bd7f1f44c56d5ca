package org.autoid.pose.core.sim;

import org.autoid.pose.core.geometry.Pose;

import java.util.List;

/**
 * What the renderer knows about a frame, for the marker on the side facing up. All image
 * positions are distorted (raw) pixel coordinates per geometry.md, obtained by projecting points
 * of the face with {@link org.autoid.pose.core.geometry.ExactCamera#project}.
 *
 * @param pose          the box's pose as rendered
 * @param sideUp        number (1..6) of the side facing up, whose marker the camera sees
 * @param sideDown      number of the side the box rests on
 * @param centre        image position of the up marker's centre
 * @param angleImgDeg   direction in the image of the up marker's +x axis, counter-clockwise on screen
 *                      from +u: {@code atan2(-dv, du)} in degrees, in [0, 360)
 * @param corners       the marker's outer corners, in the order (-3.5,-1.5), (3.5,-1.5), (3.5,1.5), (-3.5,1.5) (modules)
 * @param cellCentres   image positions of the five cell centres (-2 + i, 0), i = 0..4
 * @param cellBits      the five cells' bits as printed (true = light cell under LIGHT polarity)
 * @param modulePx      the module in pixels: mean projected length of the two long edges / 7
 * @param markerInFrame whether the whole outer rectangle (checked along its edges, since the lens bends them) lies inside the image
 */
public record GroundTruth(Pose pose, int sideUp, int sideDown, ImagePoint centre, double angleImgDeg,
                          List<ImagePoint> corners, List<ImagePoint> cellCentres, boolean[] cellBits,
                          double modulePx, boolean markerInFrame) {
    public GroundTruth {
        corners = List.copyOf(corners);
        cellCentres = List.copyOf(cellCentres);
        cellBits = cellBits.clone();
    }

    @Override public boolean[] cellBits() { return cellBits.clone(); }

    // Records compare array components by reference; compare the bits by value.
    @Override public boolean equals(Object o) {
        return o instanceof GroundTruth g && pose.equals(g.pose) && sideUp == g.sideUp && sideDown == g.sideDown
                && centre.equals(g.centre) && Double.compare(angleImgDeg, g.angleImgDeg) == 0 && corners.equals(g.corners)
                && cellCentres.equals(g.cellCentres) && java.util.Arrays.equals(cellBits, g.cellBits)
                && Double.compare(modulePx, g.modulePx) == 0 && markerInFrame == g.markerInFrame;
    }

    @Override public int hashCode() {
        return java.util.Objects.hash(pose, sideUp, sideDown, centre, angleImgDeg, corners, cellCentres, modulePx, markerInFrame)
                * 31 + java.util.Arrays.hashCode(cellBits);
    }

    @Override public String toString() {
        return "GroundTruth[side " + sideUp + " up (" + sideDown + " down), centre " + centre + ", angleImg " + angleImgDeg
                + "°, module " + modulePx + " px, inFrame " + markerInFrame + ", pose " + pose + ", corners " + corners + "]";
    }

    public double centreU() { return centre.u(); }
    public double centreV() { return centre.v(); }
}

package org.autoid.pose.core.vision;

/**
 * A collection with its holes filled (paper §4.4, Figure 8): the solid 7u × 3u bar of the marker.
 * Centre from the first moments, axis from the least second moment (§4.5).
 *
 * <p>The paper prints θ as ½·tan⁻¹(M_xx / (M_xx − M_yy)) with a sin⁻¹ variant; both are garbled.
 * The least-second-moment axis (Horn, Robot Vision, ch. 3) is θ = ½·atan2(2·M_xy, M_xx − M_yy),
 * which is what is used here; it is measured from +x toward +y in image coordinates (y down).
 *
 * @param area   filled area in pixels
 * @param holes  number of 4-connected holes that were filled
 * @param cx,cy  centre, continuous pixel coordinates
 * @param theta  axis angle in radians in (-π/2, π/2], image coordinates (clockwise on screen)
 * @param length extent along the axis, {@code sqrt(12 λ1)} — exact for a solid rectangle
 * @param width  extent across the axis, {@code sqrt(12 λ2)}
 */
public record FilledBar(int area, int holes, double cx, double cy, double theta, double length, double width) {

    public static FilledBar fromMoments(int area, int holes, double cx, double cy, double mxx, double mxy, double myy) {
        double theta = 0.5 * Math.atan2(2 * mxy, mxx - myy);
        double mean = (mxx + myy) / 2, dev = Math.sqrt((mxx - myy) * (mxx - myy) / 4 + mxy * mxy);
        double l1 = mean + dev, l2 = Math.max(0, mean - dev);
        return new FilledBar(area, holes, cx, cy, theta, Math.sqrt(12 * l1), Math.sqrt(12 * l2));
    }

    public double aspect() { return width > 0 ? length / width : Double.POSITIVE_INFINITY; }

    /** Filled area over the area of the rectangle the moments describe; 1 for a solid rectangle. */
    public double rectangularity() { return area / (length * width); }
}

package org.autoid.pose.core.vision;

/**
 * A collection with its holes filled (paper §4.4, Figure 8): the solid 7u × 3u bar of the marker.
 * Centre from the first moments, axis from the least second moment (§4.5).
 *
 * <p>The paper prints θ as ½·tan⁻¹(M_xx / (M_xx − M_yy)) with a sin⁻¹ variant; both are garbled.
 * The least-second-moment axis (Horn, Robot Vision, ch. 3) is θ = ½·atan2(2·M_xy, M_xx − M_yy),
 * which is what is used here; it is measured from +x toward +y in image coordinates (y down).
 *
 * <p>A value with a record's accessors, equality and text. Bars handed out by public methods are
 * new and never change; inside this package the detector's stages fill their own scratch bars
 * ({@link #set}, {@link #setFromMoments}) so a frame allocates none (issue 16), and such a bar is
 * valid until its owner's next call.
 *
 * area   filled area in pixels;
 * holes  number of 4-connected holes that were filled;
 * cx,cy  centre, continuous pixel coordinates;
 * theta  axis angle in radians in (-π/2, π/2], image coordinates (clockwise on screen);
 * length extent along the axis, {@code sqrt(12 λ1)} — exact for a solid rectangle;
 * width  extent across the axis, {@code sqrt(12 λ2)}.
 */
public final class FilledBar {
    private int area, holes;
    private double cx, cy, theta, length, width;

    public FilledBar(int area, int holes, double cx, double cy, double theta, double length, double width) {
        set(area, holes, cx, cy, theta, length, width);
    }

    /** A scratch bar of this package, filled by {@link #set} before use. */
    FilledBar() {}

    public static FilledBar fromMoments(int area, int holes, double cx, double cy, double mxx, double mxy, double myy) {
        return new FilledBar().setFromMoments(area, holes, cx, cy, mxx, mxy, myy);
    }

    /** As {@link #fromMoments}, into this (scratch) bar. */
    FilledBar setFromMoments(int area, int holes, double cx, double cy, double mxx, double mxy, double myy) {
        double theta = 0.5 * Math.atan2(2 * mxy, mxx - myy);
        double mean = (mxx + myy) / 2, dev = Math.sqrt((mxx - myy) * (mxx - myy) / 4 + mxy * mxy);
        double l1 = mean + dev, l2 = Math.max(0, mean - dev);
        return set(area, holes, cx, cy, theta, Math.sqrt(12 * l1), Math.sqrt(12 * l2));
    }

    /** Fills this (scratch) bar. */
    FilledBar set(int area, int holes, double cx, double cy, double theta, double length, double width) {
        this.area = area; this.holes = holes; this.cx = cx; this.cy = cy; this.theta = theta; this.length = length; this.width = width;
        return this;
    }

    public int area() { return area; }
    public int holes() { return holes; }
    public double cx() { return cx; }
    public double cy() { return cy; }
    public double theta() { return theta; }
    public double length() { return length; }
    public double width() { return width; }

    public double aspect() { return width > 0 ? length / width : Double.POSITIVE_INFINITY; }

    /** Filled area over the area of the rectangle the moments describe; 1 for a solid rectangle. */
    public double rectangularity() { return area / (length * width); }

    @Override
    public boolean equals(Object o) {
        return o instanceof FilledBar b && area == b.area && holes == b.holes && Double.compare(cx, b.cx) == 0 && Double.compare(cy, b.cy) == 0
                && Double.compare(theta, b.theta) == 0 && Double.compare(length, b.length) == 0 && Double.compare(width, b.width) == 0;
    }

    @Override
    public int hashCode() {
        int h = 31 * area + holes;
        h = 31 * h + Double.hashCode(cx);
        h = 31 * h + Double.hashCode(cy);
        h = 31 * h + Double.hashCode(theta);
        h = 31 * h + Double.hashCode(length);
        return 31 * h + Double.hashCode(width);
    }

    @Override
    public String toString() {
        return "FilledBar[area=" + area + ", holes=" + holes + ", cx=" + cx + ", cy=" + cy + ", theta=" + theta + ", length=" + length + ", width=" + width + "]";
    }
}

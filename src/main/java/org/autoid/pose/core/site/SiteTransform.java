package org.autoid.pose.core.site;

import java.util.Locale;

/**
 * Where a station's table frame (geometry.md's world frame: origin on the table under the
 * camera, metres) lies on the site's floor plan: its origin at ({@code x}, {@code y}) site metres,
 * its x axis turned {@code yawDeg} counter-clockwise from the site's x axis. A rigid motion in
 * the plane: the tables are level, so z (height above the table) is kept as it is.
 */
public record SiteTransform(double x, double y, double yawDeg) {
    public static final SiteTransform IDENTITY = new SiteTransform(0, 0, 0);

    public SiteTransform {
        if (!Double.isFinite(x) || !Double.isFinite(y) || !Double.isFinite(yawDeg)) {
            throw new IllegalArgumentException("site pose must be finite numbers");
        }
    }

    /** {@code X,Y,YAW_DEG} as on the command line ({@code --site-pose 2.5,0,90}). */
    public static SiteTransform parse(String text) {
        String[] p = text.split(",");
        if (p.length != 3) throw new IllegalArgumentException("--site-pose must be X,Y,YAW_DEG (metres, metres, degrees), was '" + text + "'");
        try {
            return new SiteTransform(Double.parseDouble(p[0].trim()), Double.parseDouble(p[1].trim()), Double.parseDouble(p[2].trim()));
        } catch (NumberFormatException e) {
            throw new IllegalArgumentException("--site-pose must be X,Y,YAW_DEG (metres, metres, degrees), was '" + text + "'");
        }
    }

    /** A point of the table frame in site metres: rotate by the yaw, then translate. */
    public double[] toSite(double tx, double ty) {
        double a = Math.toRadians(yawDeg), c = Math.cos(a), s = Math.sin(a);
        return new double[] {x + c * tx - s * ty, y + s * tx + c * ty};
    }

    /** The inverse of {@link #toSite}: a site point in this table's frame. */
    public double[] toTable(double sx, double sy) {
        double a = Math.toRadians(yawDeg), c = Math.cos(a), s = Math.sin(a);
        double dx = sx - x, dy = sy - y;
        return new double[] {c * dx + s * dy, -s * dx + c * dy};
    }

    /** A yaw of the table frame as a site yaw, in [0, 360). */
    public double toSiteYaw(double tableYawDeg) {
        return Angles.normalize(tableYawDeg + yawDeg);
    }

    @Override
    public String toString() {
        return String.format(Locale.ROOT, "%.3f,%.3f,%.2f", x, y, yawDeg);
    }
}

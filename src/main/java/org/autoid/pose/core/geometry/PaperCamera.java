package org.autoid.pose.core.geometry;

/**
 * The paper's approximate model (§5.1.5, kept as {@code --model paper}): the marker centre is
 * mapped linearly across the trapezoidal footprint of the tilted camera on the plane of the box's
 * top face. The printed formula has a typo (a {@code +} where the difference belongs); this is
 * its intended form, as geometry.md states. No lens model: the paper corrected the image first.
 */
public final class PaperCamera implements CameraModel {
    private final CameraParams p;

    public PaperCamera(CameraParams p) { this.p = p; }

    @Override public CameraParams params() { return p; }

    @Override
    public Vec3 pixelToPlane(double u, double v, double planeZ) {
        double h = p.heightM() - planeZ;
        double a = Math.toRadians(p.fovXDeg()), b = Math.toRadians(p.fovYDeg());
        double phi = Math.toRadians(p.tiltXDeg()), gam = Math.toRadians(p.tiltYDeg());
        double xbar = u / p.width();
        double ybar = (p.height() - v) / p.height(); // measured upward
        double lo = Math.tan(phi - a / 2), hi = Math.tan(phi + a / 2);
        double x = h * (lo + (hi - lo) * xbar);
        double lo2 = Math.tan(gam - b / 2), hi2 = Math.tan(gam + b / 2);
        double y = h * (lo2 + (hi2 - lo2) * ybar);
        return new Vec3(x, y, planeZ);
    }
}

package org.autoid.pose.core.geometry;

/**
 * The paper's approximate model (§5.1.5, kept as {@code --model paper}): the marker centre is
 * mapped linearly across the trapezoidal footprint of the tilted camera on the plane of the box's
 * top face. The printed formula has a typo (a {@code +} where the difference belongs); this is
 * its intended form, as geometry.md states. As in the paper, the pixel is first lens-corrected
 * (§4.1, the same radial model as the exact camera) and then mapped linearly.
 */
public final class PaperCamera implements CameraModel {
    private final CameraParams p;
    private final ExactCamera lens;

    public PaperCamera(CameraParams p) {
        this.p = p;
        this.lens = new ExactCamera(p);
    }

    @Override public CameraParams params() { return p; }

    @Override
    public Vec3 pixelToPlane(double u, double v, double planeZ) {
        // Lens-corrected pixel: where an ideal lens with the same fx, fy, cx, cy would have put it.
        double[] n = lens.pixelToNormalized(u, v);
        double uc = p.cx() + p.fx() * n[0], vc = p.cy() + p.fy() * n[1];
        double h = p.heightM() - planeZ;
        double a = Math.toRadians(p.fovXDeg()), b = Math.toRadians(p.fovYDeg());
        double phi = Math.toRadians(p.tiltXDeg()), gam = Math.toRadians(p.tiltYDeg());
        double xbar = uc / p.width();
        double ybar = (p.height() - vc) / p.height(); // the paper measures ȳ upward
        double lo = Math.tan(phi - a / 2), hi = Math.tan(phi + a / 2);
        double lo2 = Math.tan(gam - b / 2), hi2 = Math.tan(gam + b / 2);
        return new Vec3(h * (lo + (hi - lo) * xbar), h * (lo2 + (hi2 - lo2) * ybar), planeZ);
    }
}

package org.autoid.pose.core.geometry;

/**
 * The exact pinhole model with tilt and the paper's one-term radial lens (geometry.md,
 * "Exact model"). Immutable; cheap to share between threads.
 */
public final class ExactCamera implements CameraModel {
    private final CameraParams p;
    private final Vec3 c, f, r, d;
    private final double fx, fy, k;

    public ExactCamera(CameraParams p) {
        this.p = p;
        this.c = new Vec3(0, 0, p.heightM());
        this.f = new Vec3(Math.tan(Math.toRadians(p.tiltXDeg())), Math.tan(Math.toRadians(p.tiltYDeg())), -1).normalize();
        this.r = f.cross(Vec3.Y).normalize();
        this.d = f.cross(r);
        this.fx = p.fx();
        this.fy = p.fy();
        this.k = p.lensK();
    }

    @Override public CameraParams params() { return p; }

    public Vec3 centre() { return c; }
    public Vec3 axis() { return f; }
    public Vec3 right() { return r; }
    public Vec3 down() { return d; }

    /** Camera coordinates (X, Y, Z) of a world point; Z > 0 in front of the camera. */
    public Vec3 toCamera(Vec3 world) {
        Vec3 q = world.minus(c);
        return new Vec3(q.dot(r), q.dot(d), q.dot(f));
    }

    /** Distorted pixel (u, v) of a world point, or null if it lies behind the camera. */
    public double[] project(Vec3 world) {
        Vec3 q = toCamera(world);
        if (q.z() <= 1e-12) return null;
        return normalizedToPixel(q.x() / q.z(), q.y() / q.z());
    }

    /** Undistorted normalized (x, y) → distorted pixel (u, v): {@code x_d = x (1 + k r²)}. */
    public double[] normalizedToPixel(double x, double y) {
        double s = 1 + k * (x * x + y * y);
        return new double[] {p.cx() + fx * x * s, p.cy() + fy * y * s};
    }

    /**
     * Distorted pixel → undistorted normalized (x, y). Inverts {@code r_d = r (1 + k r²)} by Newton's
     * method on the radius; converges in a few steps for the small |k| of real lenses.
     */
    public double[] pixelToNormalized(double u, double v) {
        double xd = (u - p.cx()) / fx, yd = (v - p.cy()) / fy;
        double s = undistortScale(Math.hypot(xd, yd), k);
        return new double[] {xd * s, yd * s};
    }

    /**
     * The factor {@code r / r_d} that undoes the lens at distorted radius {@code r_d}: inverts
     * {@code r_d = r (1 + k r²)} by Newton's method on the radius, which converges in a few steps
     * for the small |k| of real lenses. Static and allocation-free for per-pixel callers.
     */
    public static double undistortScale(double rd, double k) {
        if (rd < 1e-15 || k == 0) return 1;
        double rr = rd;
        for (int i = 0; i < 20; i++) {
            double r2 = rr * rr;
            double step = (rr + k * r2 * rr - rd) / (1 + 3 * k * r2);
            rr -= step;
            if (Math.abs(step) < 1e-15) break;
        }
        return rr / rd;
    }

    /** Unit ray direction in the world for a distorted pixel. */
    public Vec3 ray(double u, double v) {
        double[] n = pixelToNormalized(u, v);
        return r.times(n[0]).plus(d.times(n[1])).plus(f).normalize();
    }

    @Override
    public Vec3 pixelToPlane(double u, double v, double planeZ) {
        Vec3 dir = ray(u, v);
        if (Math.abs(dir.z()) < 1e-12) return null;
        double t = (planeZ - c.z()) / dir.z();
        if (t <= 0) return null;
        return c.plus(dir.times(t));
    }
}

package org.autoid.pose.core.geometry;

/**
 * A box's Length, Width, Height in metres (PML measurements, paper Fig. 11) and the module of
 * its markers. The module defaults to marker.md's rule
 * {@code u = min over faces(min(long edge / 9, short edge / 5))} unless the PML states one.
 */
public record BoxDimensions(double length, double width, double height, double module) {
    public BoxDimensions {
        check("Length", length); check("Width", width); check("Height", height); check("Module", module);
    }

    private static void check(String what, double v) {
        if (!(v > 0) || Double.isInfinite(v)) throw new IllegalArgumentException(what + " must be a positive number of metres, was " + v);
    }

    public static BoxDimensions of(double length, double width, double height) {
        return new BoxDimensions(length, width, height, defaultModule(length, width, height));
    }

    public static double defaultModule(double l, double w, double h) {
        double[][] faces = {{l, w}, {l, h}, {w, h}};
        double u = Double.MAX_VALUE;
        for (double[] f : faces) {
            double lo = Math.min(f[0], f[1]), hi = Math.max(f[0], f[1]);
            u = Math.min(u, Math.min(hi / 9, lo / 5));
        }
        return u;
    }

    /** Size along a box-frame axis: 0 = x (Length), 1 = y (Width), 2 = z (Height). */
    public double along(int axis) { return axis == 0 ? length : axis == 1 ? width : height; }
}

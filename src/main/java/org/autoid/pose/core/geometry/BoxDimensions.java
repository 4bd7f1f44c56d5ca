package org.autoid.pose.core.geometry;

/**
 * A box's Length, Width, Height in metres (PML measurements, paper Fig. 11) and the module of
 * its markers. The module defaults to marker.md's rule
 * {@code u = min(Length / 9, Width / 9, Height / 5)} unless the PML states one: the marker with its
 * quiet zone (9u along its axis, 5u across) must fit every face with the axes marker.md fixes per side
 * (along: Length for sides 1-4, Width for 5 and 6; across: Width for 1 and 2, Height for 3-6).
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
        return Math.min(Math.min(l / 9, w / 9), h / 5);
    }

    /** Size along a box-frame axis: 0 = x (Length), 1 = y (Width), 2 = z (Height). */
    public double along(int axis) { return axis == 0 ? length : axis == 1 ? width : height; }
}

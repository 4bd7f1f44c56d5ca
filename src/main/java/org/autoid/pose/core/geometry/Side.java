package org.autoid.pose.core.geometry;

/**
 * The six sides of a box and where their markers sit (marker.md, "Placement on the box").
 * Box frame: x along Length, y along Width, z along Height.
 */
public enum Side {
    TOP(1, new Vec3(0, 0, 1), Vec3.X, 2),
    BOTTOM(2, new Vec3(0, 0, -1), Vec3.X, 2),
    FRONT(3, new Vec3(0, -1, 0), Vec3.X, 1),
    BACK(4, new Vec3(0, 1, 0), Vec3.X, 1),
    LEFT(5, new Vec3(-1, 0, 0), Vec3.Y, 0),
    RIGHT(6, new Vec3(1, 0, 0), Vec3.Y, 0);

    /** Side number printed in the marker's cells. */
    public final int number;
    /** Outward normal of the face in the box frame. */
    public final Vec3 normal;
    /** Direction of the marker's x axis (reading direction) in the box frame. */
    public final Vec3 markerAxis;
    /** Box axis along the normal: the vertical extent when this side faces up. */
    public final int normalAxis;

    Side(int number, Vec3 normal, Vec3 markerAxis, int normalAxis) {
        this.number = number; this.normal = normal; this.markerAxis = markerAxis; this.normalAxis = normalAxis;
    }

    public static Side of(int number) {
        if (number < 1 || number > 6) throw new IllegalArgumentException("no side " + number + " (sides are 1..6)");
        return values()[number - 1];
    }

    /** The side the box rests on when this side faces up. */
    public Side opposite() {
        return switch (this) {
            case TOP -> BOTTOM; case BOTTOM -> TOP; case FRONT -> BACK; case BACK -> FRONT; case LEFT -> RIGHT; case RIGHT -> LEFT;
        };
    }

    /** The marker's y axis in the box frame: left of x, so that x × y = normal. */
    public Vec3 markerYAxis() { return normal.cross(markerAxis); }

    /** Vertical extent {@code e} of the box when this side faces up. */
    public double verticalExtent(BoxDimensions box) { return box.along(normalAxis); }

    /** Marker edge lengths (long, short) that fit this face: the face's two edges other than the normal. */
    public double[] faceEdges(BoxDimensions box) {
        int ax = markerAxis.x() != 0 ? 0 : markerAxis.y() != 0 ? 1 : 2;
        int other = 3 - ax - normalAxis;
        return new double[] {box.along(ax), box.along(other)};
    }
}

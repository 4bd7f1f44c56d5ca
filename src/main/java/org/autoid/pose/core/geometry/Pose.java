package org.autoid.pose.core.geometry;

/**
 * A box's pose on the table (geometry.md, "The pose"): centre in world metres, the side facing
 * up, the yaw of that side's marker axis in [0, 360), and the full rotation box → world.
 */
public record Pose(Vec3 centre, Side sideUp, double yawDeg, Rotation rotation) {

    /** The pose of a box resting on the table with {@code sideUp} up, centred over (x, y). */
    public static Pose resting(BoxDimensions box, Side sideUp, double x, double y, double yawDeg) {
        double yaw = normalizeDeg(yawDeg);
        double t = Math.toRadians(yaw);
        Rotation r = Rotation.mapping(sideUp.markerAxis, sideUp.normal, new Vec3(Math.cos(t), Math.sin(t), 0), Vec3.Z);
        return new Pose(new Vec3(x, y, sideUp.verticalExtent(box) / 2), sideUp, yaw, r);
    }

    public Side sideDown() { return sideUp.opposite(); }

    /** A point given in the box frame (metres from the box centre) in world coordinates. */
    public Vec3 toWorld(Vec3 boxPoint) { return centre.plus(rotation.apply(boxPoint)); }

    public static double normalizeDeg(double deg) {
        double d = deg % 360.0;
        if (d < 0) d += 360.0;
        return d >= 360.0 ? 0.0 : d;
    }
}

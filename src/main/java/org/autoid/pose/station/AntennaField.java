package org.autoid.pose.station;

/**
 * Where the simulated reader's antenna reads a tag: a disc on the table, centre (x, y) and
 * radius in metres (world frame, geometry.md). A box is in the field while its centre, projected
 * on the table, lies inside the disc. The default covers the middle of the paper rig's view: the
 * rig is tilted 5° toward +x, so its view centre on the table is at x = 0.55 m · tan 5° ≈ 0.048 m;
 * a 0.09 m radius keeps a 0.10 × 0.05 × 0.05 m box's up marker inside the 320×240 image anywhere in
 * the field.
 */
public record AntennaField(double x, double y, double radius) {
    public static final AntennaField DEFAULT = new AntennaField(0.048, 0, 0.09);

    public AntennaField {
        if (!(radius > 0)) throw new IllegalArgumentException("antenna field radius must be > 0 m, was " + radius);
    }

    public boolean contains(double px, double py) {
        double dx = px - x, dy = py - y;
        return dx * dx + dy * dy <= radius * radius;
    }
}

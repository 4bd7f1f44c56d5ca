package org.autoid.pose.core.site;

import java.util.Objects;

/**
 * One station's pose of one object, already in site coordinates.
 *
 * @param station  the station's id
 * @param epc      the object's EPC (pure-identity URI, or the reader's hex)
 * @param x        site metres
 * @param y        site metres
 * @param z        height of the box centre above the table, metres
 * @param yawDeg   site yaw, degrees in [0, 360)
 * @param sideUp   the side facing up (1..6)
 * @param quality  the station's quality figure (0..1), the fusion weight
 * @param timeMs   the frame's capture time, epoch milliseconds
 */
public record Observation(String station, String epc, double x, double y, double z, double yawDeg, int sideUp,
                          double quality, long timeMs) {
    public Observation {
        Objects.requireNonNull(station, "station");
        Objects.requireNonNull(epc, "epc");
        yawDeg = Angles.normalize(yawDeg);
    }
}

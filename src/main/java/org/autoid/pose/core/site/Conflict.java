package org.autoid.pose.core.site;

/**
 * Two stations disagree about one object beyond the tolerance ({@link SiteFusion#MAX_DISTANCE_M},
 * {@link SiteFusion#MAX_YAW_DEG}) or about its side up: reported, never averaged away.
 */
public record Conflict(String epc, Observation a, Observation b, double distanceM, double yawDiffDeg) {
    public boolean sideDiffers() {
        return a.sideUp() != b.sideUp();
    }
}

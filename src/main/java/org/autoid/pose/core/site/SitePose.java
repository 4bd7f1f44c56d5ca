package org.autoid.pose.core.site;

import java.util.List;

/**
 * An object's pose on the site: one station's observation, or several overlapping stations'
 * observations fused.
 *
 * @param seenBy the stations whose observations it is made of, best quality first
 */
public record SitePose(String epc, double x, double y, double z, double yawDeg, int sideUp, double quality, long timeMs,
                       List<String> seenBy) {
    public SitePose {
        seenBy = List.copyOf(seenBy);
    }

    static SitePose of(Observation o) {
        return new SitePose(o.epc(), o.x(), o.y(), o.z(), o.yawDeg(), o.sideUp(), o.quality(), o.timeMs(), List.of(o.station()));
    }
}

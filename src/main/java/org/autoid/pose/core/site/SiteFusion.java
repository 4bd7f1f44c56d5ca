package org.autoid.pose.core.site;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;

/**
 * Fuses overlapping stations' observations of one object taken at (nearly) the same time (the
 * paper's §6.3: space "tessellated with multiple, overlapping reader fields"). Observations that
 * agree within 10 mm and 2° and name the same side up are averaged, weighted by quality (the yaw
 * as a weighted mean on the circle); an observation that disagrees with the best one is a
 * {@link Conflict} naming both stations and is left out of the average, so a wrong station never
 * drags the pose halfway.
 */
public final class SiteFusion {
    /** Agreement limits (issue 14). */
    public static final double MAX_DISTANCE_M = 0.010, MAX_YAW_DEG = 2.0;

    private SiteFusion() {}

    public record Result(SitePose pose, List<Conflict> conflicts) {}

    /** @param obs one observation per station, non-empty */
    public static Result fuse(List<Observation> obs) {
        if (obs.isEmpty()) throw new IllegalArgumentException("nothing to fuse");
        List<Observation> sorted = new ArrayList<>(obs);
        sorted.sort(Comparator.comparingDouble(Observation::quality).reversed().thenComparing(Observation::station));
        Observation best = sorted.get(0);
        List<Observation> agree = new ArrayList<>();
        List<Conflict> conflicts = new ArrayList<>();
        agree.add(best);
        for (Observation o : sorted.subList(1, sorted.size())) {
            double d = Math.hypot(o.x() - best.x(), o.y() - best.y());
            double dz = Math.abs(o.z() - best.z());
            double dyaw = Angles.difference(o.yawDeg(), best.yawDeg());
            if (Math.hypot(d, dz) > MAX_DISTANCE_M || dyaw > MAX_YAW_DEG || o.sideUp() != best.sideUp()) {
                conflicts.add(new Conflict(best.epc(), best, o, Math.hypot(d, dz), dyaw));
            } else {
                agree.add(o);
            }
        }
        if (agree.size() == 1) return new Result(SitePose.of(best), conflicts);
        double w = 0, x = 0, y = 0, z = 0, c = 0, s = 0, q = 0;
        long t = 0;
        List<String> seen = new ArrayList<>();
        for (Observation o : agree) {
            // a zero-quality observation still counts a little, so all-zero weights stay defined
            double wi = Math.max(o.quality(), 1e-6);
            w += wi;
            x += wi * o.x();
            y += wi * o.y();
            z += wi * o.z();
            c += wi * Math.cos(Math.toRadians(o.yawDeg()));
            s += wi * Math.sin(Math.toRadians(o.yawDeg()));
            q = Math.max(q, o.quality());
            t = Math.max(t, o.timeMs());
            seen.add(o.station());
        }
        SitePose p = new SitePose(best.epc(), x / w, y / w, z / w, Angles.normalize(Math.toDegrees(Math.atan2(s, c))), best.sideUp(),
                q, t, seen);
        return new Result(p, conflicts);
    }
}

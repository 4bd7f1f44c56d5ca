package org.autoid.pose.core.site;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;

/**
 * Every object's last site pose, from the stations' observations as they arrive. For each EPC it
 * keeps each station's last two observations. An update fuses the observations of all stations
 * that saw the object within {@code windowMs} of the newest one, each first carried to that
 * instant along its own station's velocity (stations' frames are not synchronised: a box on a
 * conveyor at 0.5 m/s moves 17 mm between two frames at 30 frames/s, more than the 10 mm the
 * stations may disagree by). A station with only one observation yet is carried along the
 * object's velocity. Older observations are from a station the object has left: that is the
 * hand-off, the object goes on under the same EPC from the next station, never a gap and never
 * a fusion of where it was with where it is. An observation older than its station's last one (a
 * late redelivery) changes nothing.
 */
public final class ObjectTracker {
    /** Velocities from observations further apart than this are not trusted. */
    static final long MAX_VELOCITY_DT_MS = 500;

    private final long windowMs;
    private final Map<String, Map<String, Observation[]>> byEpc = new HashMap<>(); // [last, previous]
    private final Map<String, SitePose[]> last = new HashMap<>(); // [last, previous with an earlier time]

    public record Update(SitePose pose, List<Conflict> conflicts) {}

    /** @param windowMs how close in time two stations' observations must be to be fused (e.g. 100) */
    public ObjectTracker(long windowMs) {
        this.windowMs = windowMs;
    }

    /** The object's new site pose, or null when {@code o} is older than what its station already gave. */
    public Update add(Observation o) {
        Map<String, Observation[]> st = byEpc.computeIfAbsent(o.epc(), k -> new HashMap<>());
        Observation[] h = st.get(o.station());
        if (h != null && h[0].timeMs() > o.timeMs()) return null;
        st.put(o.station(), new Observation[] {o, h == null ? null : h[0]});
        long newest = st.values().stream().mapToLong(x -> x[0].timeMs()).max().orElse(o.timeMs());
        double[] objectVelocity = velocity(last.get(o.epc()));
        List<Observation> current = new ArrayList<>();
        for (var it = st.values().iterator(); it.hasNext(); ) {
            Observation[] x = it.next();
            long age = newest - x[0].timeMs();
            if (age <= windowMs) {
                double[] v = x[1] != null ? velocity(x[0], x[1]) : null;
                current.add(carried(x[0], v != null ? v : objectVelocity, newest));
            } else if (age > 60_000) {
                it.remove(); // long gone from that station
            }
        }
        SiteFusion.Result r = SiteFusion.fuse(current);
        SitePose[] prev = last.get(o.epc());
        SitePose p = r.pose();
        if (prev == null) last.put(o.epc(), new SitePose[] {p, null});
        else if (p.timeMs() > prev[0].timeMs()) last.put(o.epc(), new SitePose[] {p, prev[0]});
        else last.put(o.epc(), new SitePose[] {p, prev[1]});
        return new Update(p, r.conflicts());
    }

    /** (vx, vy, vyaw) per ms, or null. */
    private static double[] velocity(Observation a, Observation b) {
        long dt = a.timeMs() - b.timeMs();
        if (dt <= 0 || dt > MAX_VELOCITY_DT_MS || a.sideUp() != b.sideUp()) return null;
        return new double[] {(a.x() - b.x()) / dt, (a.y() - b.y()) / dt, signedTurn(b.yawDeg(), a.yawDeg()) / dt};
    }

    private static double[] velocity(SitePose[] h) {
        if (h == null || h[1] == null) return null;
        long dt = h[0].timeMs() - h[1].timeMs();
        if (dt <= 0 || dt > MAX_VELOCITY_DT_MS) return null;
        return new double[] {(h[0].x() - h[1].x()) / dt, (h[0].y() - h[1].y()) / dt, signedTurn(h[1].yawDeg(), h[0].yawDeg()) / dt};
    }

    private static double signedTurn(double from, double to) {
        double d = Angles.normalize(to - from);
        return d > 180 ? d - 360 : d;
    }

    private static Observation carried(Observation o, double[] v, long toMs) {
        long dt = toMs - o.timeMs();
        if (v == null || dt == 0) return o;
        return new Observation(o.station(), o.epc(), o.x() + v[0] * dt, o.y() + v[1] * dt, o.z(), o.yawDeg() + v[2] * dt, o.sideUp(),
                o.quality(), toMs);
    }

    public SitePose last(String epc) {
        SitePose[] h = last.get(epc);
        return h == null ? null : h[0];
    }

    public Map<String, SitePose> all() {
        Map<String, SitePose> m = new HashMap<>();
        last.forEach((k, v) -> m.put(k, v[0]));
        return m;
    }
}

package org.autoid.pose.core.site;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;

/**
 * Every object's last site pose, from the stations' observations as they arrive. For each EPC it
 * keeps each station's latest observation; an update fuses the observations of all stations
 * that saw the object within {@code windowMs} of the newest one (older ones are from a station
 * the object has left: that is the hand-off, the object goes on under the same EPC from the
 * next station's observation, never a gap and never a fusion of where it was with where it is).
 * An observation older than the station's previous one (a late redelivery) changes nothing.
 */
public final class ObjectTracker {
    private final long windowMs;
    private final Map<String, Map<String, Observation>> byEpc = new HashMap<>();
    private final Map<String, SitePose> last = new HashMap<>();

    public record Update(SitePose pose, List<Conflict> conflicts) {}

    /** @param windowMs how close in time two stations' observations must be to be fused (e.g. 100) */
    public ObjectTracker(long windowMs) {
        this.windowMs = windowMs;
    }

    /** The object's new site pose, or null when {@code o} is older than what its station already gave. */
    public Update add(Observation o) {
        Map<String, Observation> st = byEpc.computeIfAbsent(o.epc(), k -> new HashMap<>());
        Observation prev = st.get(o.station());
        if (prev != null && prev.timeMs() > o.timeMs()) return null;
        st.put(o.station(), o);
        long newest = st.values().stream().mapToLong(Observation::timeMs).max().orElse(o.timeMs());
        List<Observation> current = new ArrayList<>();
        for (var it = st.values().iterator(); it.hasNext(); ) {
            Observation x = it.next();
            if (newest - x.timeMs() <= windowMs) current.add(x);
            else if (newest - x.timeMs() > 60_000) it.remove(); // long gone from that station
        }
        SiteFusion.Result r = SiteFusion.fuse(current);
        last.put(o.epc(), r.pose());
        return new Update(r.pose(), r.conflicts());
    }

    public SitePose last(String epc) {
        return last.get(epc);
    }

    public Map<String, SitePose> all() {
        return Map.copyOf(last);
    }
}

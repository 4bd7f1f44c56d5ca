package org.autoid.pose.core.track;

import java.util.Collection;
import java.util.Map;
import java.util.TreeMap;

/** Which zone of the table each reader antenna covers (antenna ids 1..4, as BRI's ANTS). Empty: no zones. */
public record AntennaZones(Map<Integer, Zone> zones) {
    public static final AntennaZones NONE = new AntennaZones(Map.of());

    public AntennaZones {
        for (int a : zones.keySet())
            if (a < 1 || a > 4) throw new IllegalArgumentException("antenna ids are 1..4 (BRI ANTS), was " + a);
        zones = java.util.Collections.unmodifiableMap(new TreeMap<>(zones));
    }

    public boolean isEmpty() {
        return zones.isEmpty();
    }

    public Zone zone(int antenna) {
        return zones.get(antenna);
    }

    /** True when (x, y) lies in the zone of any of these antennas. */
    public boolean inAny(Collection<Integer> antennas, double x, double y) {
        for (int a : antennas) {
            Zone z = zones.get(a);
            if (z != null && z.contains(x, y)) return true;
        }
        return false;
    }

    /** True when (x, y) lies in some antenna's zone. */
    public boolean inAnyZone(double x, double y) {
        return inAny(zones.keySet(), x, y);
    }

    /** The antennas whose zone holds (x, y). */
    public java.util.Set<Integer> antennasAt(double x, double y) {
        java.util.Set<Integer> out = new java.util.TreeSet<>();
        zones.forEach((a, z) -> { if (z.contains(x, y)) out.add(a); });
        return out;
    }
}

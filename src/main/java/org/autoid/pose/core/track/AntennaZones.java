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

    /**
     * How far inside a zone a track must be to count as surely in it, and how far outside to count as surely out: an
     * antenna's field has no sharp edge and a track's position is an estimate, so a box on a zone's edge may or may
     * not be read (issue 13; a box 0.5 mm outside a zone, seen 0.5 mm inside, got a hidden box's EPC in NoSwapProperties).
     */
    public static final double EDGE_M = 0.005;

    /** True when (x, y) lies at least {@link #EDGE_M} inside the zone of one of these antennas: a box there is read by it. */
    public boolean surelyInAny(Collection<Integer> antennas, double x, double y) {
        return depthInAny(antennas, x, y) >= EDGE_M;
    }

    /** True when (x, y) lies in, or within {@link #EDGE_M} of, the zone of one of these antennas: a box there may be read by it. */
    public boolean maybeInAny(Collection<Integer> antennas, double x, double y) {
        return depthInAny(antennas, x, y) >= -EDGE_M;
    }

    private double depthInAny(Collection<Integer> antennas, double x, double y) {
        double d = Double.NEGATIVE_INFINITY;
        for (int a : antennas) {
            Zone z = zones.get(a);
            if (z != null) d = Math.max(d, z.depth(x, y));
        }
        return d;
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

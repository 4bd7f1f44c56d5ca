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
     * How far a track must be from the edge of every zone taken together to count as surely read, and how far outside
     * a zone to count as surely not in it: an antenna's field has no sharp edge and a track's position is an estimate,
     * so a box on the table's covered area's edge may or may not be read (issue 13; a box 0.5 mm outside a zone, seen
     * 0.5 mm inside, got a hidden box's EPC in NoSwapProperties). Where two zones meet, a box is read by one or both.
     */
    public static final double EDGE_M = 0.005;

    /**
     * True when every point within {@link #EDGE_M} of (x, y) lies in some zone (the centre and eight points on that
     * circle): a box there is read by some antenna, so a read that does not hold its tag says it has none in range.
     */
    public boolean surelyRead(double x, double y) {
        if (!inAnyZone(x, y)) return false;
        for (int k = 0; k < 8; k++) {
            double a = k * Math.PI / 4;
            if (!inAnyZone(x + EDGE_M * Math.cos(a), y + EDGE_M * Math.sin(a))) return false;
        }
        return true;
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

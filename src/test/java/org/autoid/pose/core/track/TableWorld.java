package org.autoid.pose.core.track;

import org.autoid.pose.core.geometry.BoxDimensions;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.SplittableRandom;
import java.util.TreeSet;

/**
 * The table at the level of what the detector and the reader report, for the tracker and binder
 * tests: per frame, each visible box's marker as a {@link Sighting} (with measurement noise, and
 * the truth of whose marker it is), and the reader's field as the poller would have it (polls
 * every 0.25 s, a departure after 3 polls without the tag, antennas by zone).
 */
final class TableWorld {
    /** One box now: EPC, class, where, whether its marker can be seen. */
    record Box(int index, String epc, BoxDimensions box, boolean present, int side, double x, double y, double yaw, boolean occluded) {}

    /** What happened in one frame. */
    record Step(double t, List<Sighting> sightings, List<Integer> owner, List<FieldTag> field, List<Box> boxes, double lastReadAt) {}

    private final double pollS = 0.25;
    private final int misses = 3;
    private final AntennaZones zones;
    private final double noiseM;
    private final SplittableRandom rng;
    private final Map<String, double[]> arrival = new LinkedHashMap<>(); // epc -> {arrivedAt, missCount}
    private final Map<String, Set<Integer>> antennas = new HashMap<>();
    private final Map<String, Double> readAt = new HashMap<>();
    private double nextPoll = 0, lastPoll = Double.NEGATIVE_INFINITY;
    int extraReads;

    TableWorld(AntennaZones zones, double noiseM, long seed) {
        this.zones = zones;
        this.noiseM = noiseM;
        this.rng = new SplittableRandom(seed);
    }

    /** Advances the reader to {@code t} and makes the frame's sightings from the boxes' truth. */
    Step step(double t, List<Box> boxes, double missProbability) {
        while (nextPoll <= t) {
            poll(nextPoll, boxes, true);
            lastPoll = Math.max(lastPoll, nextPoll);
            nextPoll += pollS;
        }
        List<Sighting> s = new ArrayList<>();
        List<Integer> owner = new ArrayList<>();
        for (Box b : boxes) {
            if (!b.present() || b.occluded() || rng.nextDouble() < missProbability) continue;
            s.add(new Sighting(b.x() + rng.nextGaussian() * noiseM, b.y() + rng.nextGaussian() * noiseM, b.side(), b.yaw(),
                    b.box().module(), Set.of(b.box()), s.size()));
            owner.add(b.index());
        }
        // the detector's order is the image's, not the boxes': shuffle
        for (int i = s.size() - 1; i > 0; i--) {
            int j = rng.nextInt(i + 1);
            Sighting a = s.get(i), c = s.get(j);
            s.set(i, new Sighting(c.x(), c.y(), c.side(), c.yawDeg(), c.moduleM(), c.fits(), i));
            s.set(j, new Sighting(a.x(), a.y(), a.side(), a.yawDeg(), a.moduleM(), a.fits(), j));
            int o = owner.get(i);
            owner.set(i, owner.get(j));
            owner.set(j, o);
        }
        List<FieldTag> field = new ArrayList<>();
        for (var e : arrival.entrySet()) {
            BoxDimensions box = boxes.stream().filter(b -> b.epc().equals(e.getKey())).findFirst().orElseThrow().box();
            field.add(new FieldTag(e.getKey(), box, e.getValue()[0], antennas.getOrDefault(e.getKey(), Set.of()),
                    readAt.getOrDefault(e.getKey(), e.getValue()[0])));
        }
        return new Step(t, s, owner, field, boxes, lastPoll);
    }

    /**
     * An extra read between the polls at {@code t} (the station's read on sight, {@code TagPoller.readSoon}): of these
     * boxes, at least 50 ms after the last read, counting no misses. Returns whether it was made.
     */
    boolean readNow(double t, List<Box> boxes) {
        if (t - lastPoll < 0.05) return false;
        extraReads++;
        poll(t, boxes, false);
        lastPoll = t;
        return true;
    }

    private void poll(double t, List<Box> boxes, boolean countMisses) {
        Map<String, Set<Integer>> seen = new LinkedHashMap<>();
        for (Box b : boxes) {
            if (!b.present()) continue;
            Set<Integer> ants = zones.isEmpty() ? Set.of(1) : zones.antennasAt(b.x(), b.y());
            if (!ants.isEmpty()) seen.put(b.epc(), new TreeSet<>(ants));
        }
        for (var e : seen.entrySet()) {
            arrival.computeIfAbsent(e.getKey(), k -> new double[] {t, 0})[1] = 0;
            antennas.put(e.getKey(), e.getValue());
            readAt.put(e.getKey(), t);
        }
        for (var it = arrival.entrySet().iterator(); it.hasNext(); ) {
            var e = it.next();
            if (seen.containsKey(e.getKey()) || !countMisses) continue;
            if (++e.getValue()[1] >= misses) {
                it.remove();
                antennas.remove(e.getKey());
            }
        }
    }
}

package org.autoid.pose.station;

import org.autoid.pose.adapter.reader.TagRead;

import java.time.Instant;
import java.util.HashMap;
import java.util.Map;
import java.util.Set;
import java.util.TreeSet;

/**
 * What the poller learned about the field beyond arrivals and departures, for identity on the table
 * (issue 13): per EPC the antennas of the last successful read that saw it and when, when the
 * reader last answered, and why a departed tag left. Written by the poller's thread, read by the
 * detection thread.
 */
final class FieldReads implements FrameAnalyzer.ReadState {
    private final Map<String, Set<Integer>> antennas = new HashMap<>();
    private final Map<String, Instant> readAt = new HashMap<>();
    private final Map<String, String> departed = new HashMap<>();
    private Instant lastReadAt;
    /** Read without the lock on every frame (FrameAnalyzer's tracked-frame shortcut); written under it. */
    private volatile Instant lastArrivalAt;

    synchronized void read(Set<TagRead> seen, Instant now) {
        Map<String, Set<Integer>> ants = new HashMap<>();
        for (TagRead t : seen) ants.computeIfAbsent(t.epcHex(), k -> new TreeSet<>()).add(t.antenna());
        ants.forEach((epc, a) -> {
            a.remove(0); // 0 = the reply did not say
            antennas.put(epc, Set.copyOf(a));
            readAt.put(epc, now);
            departed.remove(epc);
        });
        lastReadAt = now;
    }

    synchronized void arrived(TagRead tag) {
        departed.remove(tag.epcHex());
        readAt.putIfAbsent(tag.epcHex(), tag.time());
        if (tag.time() != null && (lastArrivalAt == null || tag.time().isAfter(lastArrivalAt))) lastArrivalAt = tag.time();
        if (tag.antenna() > 0) antennas.putIfAbsent(tag.epcHex(), Set.of(tag.antenna()));
    }

    synchronized void departed(String epc, String reason) {
        antennas.remove(epc);
        readAt.remove(epc);
        departed.put(epc, reason);
    }

    @Override
    public Instant arrivedAt(TagRead tag) {
        return tag.time();
    }

    @Override
    public synchronized Set<Integer> antennas(TagRead tag) {
        Set<Integer> a = antennas.get(tag.epcHex());
        return a != null ? a : tag.antenna() > 0 ? Set.of(tag.antenna()) : Set.of();
    }

    @Override
    public synchronized Instant readAt(TagRead tag) {
        return readAt.getOrDefault(tag.epcHex(), tag.time());
    }

    @Override
    public Instant lastArrivalAt() {
        return lastArrivalAt;
    }

    @Override
    public synchronized Instant lastReadAt() {
        return lastReadAt;
    }

    @Override
    public synchronized String departureReason(String epcHex) {
        return departed.get(epcHex);
    }
}

package org.autoid.pose.core.track;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;

/** Runs a {@link Tracker} and a {@link Binder} over {@link TableWorld} steps and keeps score against the truth. */
final class Referee {
    final Tracker tracker;
    final Binder binder;
    long frames, boxFrames, visibleBoxFrames, visibleBound, correct, swaps, ambiguous;
    final List<String> swapLog = new ArrayList<>();
    final List<Integer> bindLatencyFrames = new ArrayList<>();
    final List<BindingEvent> events = new ArrayList<>();
    private final Map<String, Integer> framesSinceRead = new HashMap<>();
    private final Map<String, Boolean> everBound = new HashMap<>();
    /** The world played, when the script runner sets it (its reads, for the read-on-sight tests). */
    TableWorld world;

    Referee(TrackerConfig tc, BinderConfig bc, AntennaZones zones) {
        tracker = new Tracker(tc);
        binder = new Binder(bc, tracker, zones);
    }

    BinderFrame play(TableWorld.Step s) {
        TrackFrame tf = tracker.update(s.t(), s.sightings());
        BinderFrame bf = binder.update(tf, s.field(), s.lastReadAt());
        events.addAll(bf.events());
        frames++;
        Map<String, TableWorld.Box> byEpc = new HashMap<>();
        for (TableWorld.Box b : s.boxes()) byEpc.put(b.epc(), b);
        for (TagBinding tb : bf.tags()) {
            TableWorld.Box truth = byEpc.get(tb.epc());
            framesSinceRead.merge(tb.epc(), 1, Integer::sum);
            if (tb.reportable()) {
                Track tr = tf.track(tb.trackId());
                if (tr != null && tr.seen()) {
                    int owner = s.owner().get(tr.sighting());
                    if (owner != truth.index()) {
                        swaps++;
                        swapLog.add(String.format(java.util.Locale.ROOT, "t=%.3f %s bound (%s) to track %d which is box %d's marker",
                                s.t(), tb.epc(), tb.rule(), tr.id(), owner));
                    }
                }
                if (everBound.put(tb.epc(), true) == null) bindLatencyFrames.add(framesSinceRead.get(tb.epc()));
            }
        }
        java.util.Set<String> inField = new java.util.HashSet<>();
        for (TagBinding tb : bf.tags()) inField.add(tb.epc());
        framesSinceRead.keySet().retainAll(inField);
        everBound.keySet().retainAll(inField);
        for (TableWorld.Box b : s.boxes()) {
            if (!b.present()) continue;
            boxFrames++;
            if (b.occluded() || !s.owner().contains(b.index())) continue;
            visibleBoxFrames++;
            TagBinding tb = bf.tag(b.epc());
            if (tb == null) continue;
            if (!tb.bound()) {
                if (!tb.candidates().isEmpty()) ambiguous++;
                continue;
            }
            visibleBound++;
            if (!tb.reportable()) continue;
            Track tr = tf.track(tb.trackId());
            if (tr != null && tr.seen() && s.owner().get(tr.sighting()) == b.index()) correct++;
        }
        return bf;
    }
}

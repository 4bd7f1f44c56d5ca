package org.autoid.pose.core.track;

import org.autoid.pose.core.geometry.BoxDimensions;
import org.autoid.pose.core.geometry.PoseEstimate;
import org.autoid.pose.core.geometry.PoseSolver;
import org.autoid.pose.core.pose.BoxMatcher;
import org.autoid.pose.core.pose.FramePose;
import org.autoid.pose.core.pose.FrameStatus;
import org.autoid.pose.core.vision.DetectionResult;
import org.autoid.pose.core.vision.MarkerObservation;

import java.util.ArrayList;
import java.util.Collection;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Set;

/**
 * One frame of identity on the table: the detector's markers carried onto the table under every
 * known box class ({@link Sighting}s), the {@link Tracker}, the {@link Binder}, and per EPC in the
 * field its outcome — a pose from the marker of the track it is bound to, or why not. While a
 * marker's track is still being born, today's per-frame matcher ({@link BoxMatcher}: the marker
 * fits this EPC's box and no other box in the field) gives the pose with {@code bound_by module}: in a
 * still picture at once (every still is a new scene, its tracks always being born), in a live feed once a read
 * has been made since the track appeared (else a box put down unread would carry the pose of a box of its class
 * that was read but not seen yet; docs/station.md "Stills and live feeds"). Pure; one instance per station (it keeps the tracks).
 */
public final class TableTracker {
    /** One EPC's outcome: {@code pose} (status ok, no-marker or ambiguous), the track, the rule, why. */
    public record Outcome(String epc, FramePose pose, long trackId, BindingRule boundBy, String message) {}

    /** Everything one frame decided, and what it cost (nanoseconds, sightings to outcomes). */
    public record Step(double time, List<Sighting> sightings, TrackFrame tracks, BinderFrame bindings, Map<String, Outcome> outcomes,
                       long nanos) {}

    private final BoxMatcher matcher;
    private final Tracker tracker;
    private final Binder binder;

    public TableTracker(BoxMatcher matcher, TrackerConfig tc, BinderConfig bc, AntennaZones zones) {
        this.matcher = matcher;
        this.tracker = new Tracker(tc);
        this.binder = new Binder(bc, tracker, zones);
    }

    public AntennaZones zones() {
        return binder.zones();
    }

    /** The current bindings, EPC → track id. */
    public Map<String, Long> bindings() {
        return binder.bindings();
    }

    /** Names the reason of a coming departure ({@code reader offline}); see {@link Binder#departing}. */
    public void departing(String epc, String reason) {
        binder.departing(epc, reason);
    }

    /**
     * @param field      the EPCs in the field whose box is known (lookup found), in field order
     * @param classes    every box class known to the station (those of the field first), to track markers of boxes
     *                   whose tag is not (or no longer) in the field
     * @param lastReadAt when the reader last answered a read (the frames' clock)
     * @param still      the frame is a still picture, not a frame of a live feed ({@code Frame.still})
     */
    public Step step(double t, DetectionResult det, List<FieldTag> field, Collection<BoxDimensions> classes, double lastReadAt,
                     boolean still) {
        long t0 = System.nanoTime();
        PoseSolver solver = matcher.finder().solver();
        Set<BoxDimensions> all = new LinkedHashSet<>();
        for (FieldTag f : field) if (f.box() != null) all.add(f.box());
        all.addAll(classes);
        List<Sighting> sightings = new ArrayList<>();
        List<MarkerObservation> markers = det == null ? List.of() : det.markers();
        for (int m = 0; m < markers.size(); m++) {
            MarkerObservation o = markers.get(m);
            Set<BoxDimensions> fits = new LinkedHashSet<>();
            PoseEstimate first = null;
            for (BoxDimensions c : all) {
                PoseEstimate e = solver.solve(o.side(), o.u(), o.v(), o.angleImgDeg(), o.corners(), c);
                if (e != null && solver.fits(e)) {
                    fits.add(c);
                    if (first == null) first = e;
                }
            }
            if (first == null) continue; // no known box has this marker: nothing to track it as
            sightings.add(new Sighting(first.pose().centre().x(), first.pose().centre().y(), o.side(), first.pose().yawDeg(),
                    first.moduleLongM(), fits, m));
        }
        TrackFrame tf = tracker.update(t, sightings);
        BinderFrame bf = binder.update(tf, field, lastReadAt);

        List<BoxDimensions> boxes = new ArrayList<>();
        for (FieldTag f : field) boxes.add(f.box());
        List<FramePose> perFrame = det == null || boxes.isEmpty() ? List.of() : matcher.match(det, boxes);
        Map<String, Outcome> out = new LinkedHashMap<>();
        for (int i = 0; i < field.size(); i++) {
            FieldTag f = field.get(i);
            TagBinding tb = bf.tag(f.epc());
            FramePose pf = perFrame.isEmpty() ? null : perFrame.get(i);
            out.put(f.epc(), outcome(f, tb, pf, det, tf, sightings, bf, still));
        }
        return new Step(t, sightings, tf, bf, out, System.nanoTime() - t0);
    }

    private Outcome outcome(FieldTag f, TagBinding tb, FramePose perFrame, DetectionResult det, TrackFrame tf, List<Sighting> sightings,
                            BinderFrame bf, boolean still) {
        if (det == null) return new Outcome(f.epc(), FramePose.error("no detection"), -1, null, "no detection");
        if (tb != null && tb.reportable()) {
            Track tr = tf.track(tb.trackId());
            if (tr != null && tr.seen()) {
                MarkerObservation o = det.markers().get(sightings.get(tr.sighting()).marker());
                DetectionResult only = new DetectionResult(List.of(o), det.threshold(), det.usedLocal(), det.candidates(), det.rejections(),
                        det.stageNanos());
                FramePose fp = matcher.finder().find(only, f.box());
                return new Outcome(f.epc(), fp, tr.id(), tb.rule(), fp.message() + "; track " + tr.id() + " bound by " + tb.rule().word);
            }
            String why = String.format(Locale.ROOT, "track %d (bound by %s) not seen in this frame", tb.trackId(), tb.rule().word);
            return new Outcome(f.epc(), new FramePose(FrameStatus.NO_MARKER, why, null, null), tb.trackId(), tb.rule(), why);
        }
        if (tb != null && tb.bound()) {
            String why = String.format(Locale.ROOT, "track %d was re-acquired after the last read: held until a read shows no new tag of its class",
                    tb.trackId());
            return new Outcome(f.epc(), new FramePose(FrameStatus.AMBIGUOUS, why, null, null), tb.trackId(), tb.rule(), why);
        }
        // not bound: today's matcher while the marker's track is still being born
        if (perFrame != null && perFrame.status() == FrameStatus.OK) {
            int m = det.markers().indexOf(perFrame.marker());
            Track tr = null;
            for (Track k : tf.tracks()) if (k.seen() && sightings.get(k.sighting()).marker() == m) tr = k;
            boolean young = tr == null || tr.state() == TrackState.TENTATIVE;
            boolean free = tr == null || bf.byTrack(tr.id()) == null;
            boolean inZone = zones().isEmpty() || tr == null || zones().inAny(f.antennas(), tr.x(), tr.y()) && zones().surelyRead(tr.x(), tr.y());
            // live: only once a read since the track appeared shows no other tag of its class (it would be in the field)
            boolean read = still || tr != null && binder.coveredByRead(tr);
            if (young && free && inZone && read) {
                long id = tr == null ? -1 : tr.id();
                return new Outcome(f.epc(), perFrame, id, BindingRule.MODULE, perFrame.message() + "; this frame's matcher (track being born)");
            }
        }
        String why = tb == null ? "no track" : tb.reason();
        if (tb == null || tb.candidates().isEmpty()) {
            String m = perFrame != null && perFrame.status() != FrameStatus.OK ? perFrame.message() : why;
            FrameStatus st = perFrame != null && perFrame.status() == FrameStatus.AMBIGUOUS ? FrameStatus.AMBIGUOUS : FrameStatus.NO_MARKER;
            return new Outcome(f.epc(), new FramePose(st, m, null, null), -1, null, m);
        }
        return new Outcome(f.epc(), new FramePose(FrameStatus.AMBIGUOUS, "not bound: " + why, null, null), -1, null, "not bound: " + why);
    }
}

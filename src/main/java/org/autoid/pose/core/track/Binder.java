package org.autoid.pose.core.track;


import java.util.ArrayList;
import java.util.Collections;
import java.util.HashMap;
import java.util.HashSet;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Set;
import java.util.StringJoiner;

/**
 * Binds the EPCs in the reader's field to the {@link Tracker}'s tracks: a track carries at most
 * one EPC and an EPC at most one track, and every binding names its {@link BindingRule}. Each
 * frame, first what undoes bindings — a departure, the bound track's death, two tracks a marker
 * could belong to ({@link TrackFrame.Contest}) or two bound tracks closer than
 * {@link BinderConfig#tooCloseM}, a re-acquired or reborn track while a tag of its class has just
 * arrived — then a newborn track inside the gate of exactly one lost bound track inherits its
 * binding, then the rules bind what they can decide: {@code module}, {@code zone}, {@code arrival}.
 * What nothing decides stays unbound with the reason. The rules only bind when the candidate is
 * the only one both ways (one track for the EPC, one EPC for the track), so a pose is never given
 * under another box's EPC: when in doubt, {@code ambiguous}. Pure and single-threaded.
 */
public final class Binder {
    private record Bound(String epc, long track, BindingRule rule) {}

    private record ZoneMemo(Set<Integer> antennas, double since) {}

    private final BinderConfig cfg;
    private final Tracker tracker;
    private final AntennaZones zones;
    private final Map<String, Bound> byEpc = new LinkedHashMap<>();
    private final Map<Long, Bound> byTrack = new HashMap<>();
    private final Map<Long, Long> heirs = new HashMap<>();
    private final Map<Long, Double> heldSince = new HashMap<>();
    private final Map<Long, Double> lostFrom = new HashMap<>();
    /** The tracks seen in the previous frame: a track seen now and not then came back (re-acquired, or followed on after a brief miss). */
    private Set<Long> seenLast = Set.of();
    private double lastReadAt = Double.NEGATIVE_INFINITY;
    private final Map<Long, ZoneMemo> zoneMemo = new HashMap<>();
    private final Map<String, String> departReasons = new HashMap<>();
    private final List<BindingEvent> events = new ArrayList<>();

    /** {@code tracker} supplies the gates and predictions that inheritance uses. */
    public Binder(BinderConfig cfg, Tracker tracker, AntennaZones zones) {
        this.cfg = cfg;
        this.tracker = tracker;
        this.zones = zones == null ? AntennaZones.NONE : zones;
    }

    public AntennaZones zones() {
        return zones;
    }

    /** Names the reason for an EPC's coming departure (e.g. {@code reader offline}); the default is {@code departed}. */
    public void departing(String epc, String reason) {
        departReasons.put(epc, reason);
    }

    /** As {@link #update(TrackFrame, List, double)}, taking the last read as the newest read of a tag in the field. */
    public BinderFrame update(TrackFrame f, List<FieldTag> field) {
        double r = Double.NEGATIVE_INFINITY;
        for (FieldTag ft : field) r = Math.max(r, ft.readAt());
        return update(f, field, Math.max(r, lastReadAt));
    }

    /**
     * One frame. {@code lastReadAt} is when the reader last answered a read successfully (the
     * frames' clock): a track first seen after it may be a box whose tag has not been read yet, so
     * no rule binds it, and a binding carried across a loss after it is held.
     */
    public BinderFrame update(TrackFrame f, List<FieldTag> field, double lastReadAt) {
        double t = f.time();
        this.lastReadAt = lastReadAt;
        Map<String, FieldTag> tags = new LinkedHashMap<>();
        for (FieldTag ft : field) tags.put(ft.epc(), ft);
        Map<Long, Track> live = new LinkedHashMap<>();
        Map<Long, Track> dead = new HashMap<>();
        for (Track tr : f.tracks()) (tr.state() == TrackState.DEAD ? dead : live).put(tr.id(), tr);
        if (!zones.isEmpty()) {
            for (Track tr : live.values()) {
                if (!tr.seen()) continue;
                Set<Integer> z = zones.antennasAt(tr.x(), tr.y());
                ZoneMemo m = zoneMemo.get(tr.id());
                if (m == null || !m.antennas.equals(z)) zoneMemo.put(tr.id(), new ZoneMemo(z, t));
            }
            zoneMemo.keySet().retainAll(live.keySet());
        }

        // departures
        for (Bound b : List.copyOf(byEpc.values()))
            if (!tags.containsKey(b.epc)) unbind(t, b, departReasons.getOrDefault(b.epc, "departed"));
        departReasons.keySet().retainAll(tags.keySet());
        // deaths
        for (Bound b : List.copyOf(byEpc.values())) {
            if (live.containsKey(b.track)) continue;
            Track d = dead.get(b.track);
            String where = d != null && !zones.isEmpty() && !zones.inAnyZone(d.x(), d.y()) ? " after leaving every zone" : "";
            unbind(t, b, String.format(Locale.ROOT, "track %d died%s (unseen for more than %.1f s)", b.track, where,
                    tracker.config().timeoutS()));
        }
        // contests and tracks too close to keep apart
        Set<Long> contested = new HashSet<>();
        for (TrackFrame.Contest c : f.contests()) {
            contested.add(c.a());
            if (c.b() >= 0) contested.add(c.b());
            unbindTrack(t, c.a(), c.why());
            if (c.b() >= 0) unbindTrack(t, c.b(), c.why());
        }
        List<Bound> bound = List.copyOf(byTrack.values());
        for (int i = 0; i < bound.size(); i++)
            for (int j = i + 1; j < bound.size(); j++) {
                Track a = live.get(bound.get(i).track), b = live.get(bound.get(j).track);
                if (a == null || b == null) continue;
                double d = Math.hypot(a.x() - b.x(), a.y() - b.y());
                if (d < cfg.tooCloseM()) {
                    String why = String.format(Locale.ROOT, "tracks %d and %d are %.0f mm apart: too close to keep apart", a.id(), b.id(), d * 1000);
                    contested.add(a.id());
                    contested.add(b.id());
                    unbindTrack(t, a.id(), why);
                    unbindTrack(t, b.id(), why);
                }
            }
        // a lost track that came back while its identity had been passed on: the heir is in doubt
        for (var it = heirs.entrySet().iterator(); it.hasNext(); ) {
            var e = it.next();
            Track old = live.get(e.getKey());
            if (old == null || !live.containsKey(e.getValue())) {
                it.remove();
                continue;
            }
            // back by re-acquisition, or followed on after a brief miss (no re-acquisition then, but back all the same)
            if (old.seen() && (old.reacquiredAt() == t || !seenLast.contains(old.id()))) {
                unbindTrack(t, e.getValue(), String.format(Locale.ROOT, "track %d came back after passing its binding to track %d",
                        old.id(), e.getValue()));
                it.remove();
            }
        }
        // a track re-acquired in this frame is held from this frame on, so the guard below and the rules see it in doubt
        // (checked only from the next frame, a rule could give the tag that arrived meanwhile to another box first)
        for (Bound b : byTrack.values()) {
            Track tr = live.get(b.track);
            if (tr != null && tr.reacquiredAt() == t) {
                heldSince.put(tr.id(), t);
                lostFrom.put(tr.id(), tr.lostFrom());
            }
        }
        // a re-acquired or reborn bound track, held, when a tag of its class arrived since it was lost: it may be that box
        for (Bound b : List.copyOf(byTrack.values())) {
            Track tr = live.get(b.track);
            Double since = lostFrom.get(b.track);
            if (tr == null || since == null || !heldSince.containsKey(b.track)) continue;
            for (FieldTag e : tags.values()) {
                if (e.epc().equals(b.epc) || byEpc.containsKey(e.epc()) || !(e.box() == null || tr.fits(e.box()))) continue;
                if (e.arrivedAt() >= since - cfg.readLagS()) {
                    unbind(t, b, String.format(Locale.ROOT, "%s arrived after track %d was re-acquired: it may be that box",
                            e.epc(), tr.id()));
                    break;
                }
            }
        }
        // a read after the re-acquisition that brought no tag of the class: the hold ends
        heldSince.keySet().retainAll(byTrack.keySet());
        lostFrom.keySet().retainAll(heldSince.keySet());
        heldSince.values().removeIf(since -> since <= lastReadAt - cfg.readLagS());
        // inheritance: a newborn inside the gate of exactly one lost bound track
        for (long id : f.births()) {
            Track nb = live.get(id);
            if (nb == null || byTrack.containsKey(id) || contested.contains(id)) continue;
            List<Track> lostBound = new ArrayList<>();
            boolean blocked = false;
            for (Track l : live.values()) {
                if (l.state() != TrackState.LOST || Collections.disjoint(l.fits(), nb.fits())) continue;
                double[] p = tracker.predict(l, t);
                if (Math.hypot(nb.x() - p[0], nb.y() - p[1]) > tracker.gate(l.lastSeenAt(), t)) continue;
                if (byTrack.containsKey(l.id())) lostBound.add(l);
                else blocked = true;
            }
            if (blocked || lostBound.size() != 1) continue;
            Track l = lostBound.get(0);
            if (!whereRead(tags.get(byTrack.get(l.id()).epc), nb)) continue;
            double[] p = tracker.predict(l, t);
            double g = tracker.gate(l.lastSeenAt(), t);
            for (long o : f.births())
                if (o != id && live.containsKey(o) && !Collections.disjoint(live.get(o).fits(), l.fits())
                        && Math.hypot(live.get(o).x() - p[0], live.get(o).y() - p[1]) <= g) blocked = true;
            for (FieldTag e : tags.values())
                if (!byEpc.containsKey(e.epc()) && (e.box() == null || nb.fits(e.box())) && Math.abs(e.arrivedAt() - t) <= cfg.arrivalWindowS())
                    blocked = true;
            if (blocked) continue;
            Bound old = byTrack.get(l.id());
            unbind(t, old, String.format(Locale.ROOT, "passed to track %d, reborn inside track %d's gate", id, l.id()));
            bind(t, old.epc, id, old.rule, String.format(Locale.ROOT, "inherited from track %d (lost %.2f s ago)", l.id(), t - l.lastSeenAt()));
            heirs.put(l.id(), id);
            heldSince.put(id, t);
            lostFrom.put(id, l.lastSeenAt());
        }
        // module, for a bound EPC whose track is lost: when the only other track of its class is in view and no other
        // EPC fits it, that is its box (the lost track was the same box, followed no further: a stalled camera, a jump)
        for (Bound b : List.copyOf(byEpc.values())) {
            Track cur = live.get(b.track);
            FieldTag e = tags.get(b.epc);
            if (cur == null || cur.state() != TrackState.LOST || e == null || e.box() == null) continue;
            Track only = null;
            int n = 0;
            for (Track tr : live.values()) {
                if (!tr.fits(e.box()) || tr.id() == cur.id()) continue;
                if (tr.state() == TrackState.TENTATIVE || !tr.seen()) { n = 99; break; }
                only = tr;
                n++;
            }
            // the other track must have appeared after this one was lost: one seen together with it is another box
            if (n != 1 || only.firstSeenAt() < cur.lastSeenAt() || byTrack.containsKey(only.id()) || contested.contains(only.id()) || !rivals(e, only, tags).isEmpty()
                    || !whereRead(e, only) || !coveredByRead(only)) continue;
            unbind(t, b, String.format(Locale.ROOT, "moved to track %d: the only track of its class in view", only.id()));
            bind(t, b.epc, only.id(), BindingRule.MODULE, String.format(Locale.ROOT, "the only track in view that fits (was track %d)", cur.id()));
        }
        // the rules
        Map<String, String> reasons = new HashMap<>();
        boolean changed = true;
        while (changed) {
            changed = false;
            for (FieldTag e : tags.values()) {
                if (e.box() == null || byEpc.containsKey(e.epc())) continue;
                String why = decide(t, e, tags, live, contested);
                if (why == null) changed = true;
                else reasons.put(e.epc(), why);
            }
        }
        List<TagBinding> out = new ArrayList<>();
        for (FieldTag e : tags.values()) {
            if (e.box() == null) continue;
            Bound b = byEpc.get(e.epc());
            if (b != null) {
                boolean held = heldSince.containsKey(b.track);
                out.add(new TagBinding(e.epc(), b.track, b.rule, held, List.of(), held
                        ? String.format(Locale.ROOT, "bound to track %d by %s, held until a read after its re-acquisition", b.track, b.rule.word)
                        : "bound to track " + b.track + " by " + b.rule.word));
            } else out.add(new TagBinding(e.epc(), -1, null, false, candidates(e, live, contested), reasons.getOrDefault(e.epc(), "")));
        }
        Set<Long> seen = new HashSet<>();
        boolean awaitsRead = !heldSince.isEmpty();
        for (Track tr : live.values()) {
            if (!tr.seen()) continue;
            seen.add(tr.id());
            if (!byTrack.containsKey(tr.id()) && !coveredByRead(tr)) awaitsRead = true;
        }
        seenLast = seen;
        BinderFrame bf = new BinderFrame(out, events, awaitsRead);
        events.clear();
        return bf;
    }

    private List<Long> candidates(FieldTag e, Map<Long, Track> live, Set<Long> contested) {
        List<Long> c = new ArrayList<>();
        for (Track tr : live.values()) if (tr.fits(e.box()) && !byTrack.containsKey(tr.id())) c.add(tr.id());
        return c;
    }

    /** Binds {@code e} if a rule decides (returns null), else returns why not. */
    private String decide(double t, FieldTag e, Map<String, FieldTag> tags, Map<Long, Track> live, Set<Long> contested) {
        List<Track> fitting = new ArrayList<>(), unbound = new ArrayList<>(), tentative = new ArrayList<>();
        for (Track tr : live.values()) {
            if (!tr.fits(e.box())) continue;
            if (tr.state() == TrackState.TENTATIVE) {
                tentative.add(tr);
                continue;
            }
            fitting.add(tr);
            if (!byTrack.containsKey(tr.id())) unbound.add(tr);
        }
        if (unbound.isEmpty()) return tentative.isEmpty() ? "no unbound track fits its box" : "a track is being born (" + ids(tentative) + ")";
        StringJoiner why = new StringJoiner("; ", ids(unbound).isEmpty() ? "" : "unbound tracks that fit: " + ids(unbound) + "; ", "");
        // module: one track fits this EPC's box, and this EPC is the only one in the field that fits the track
        // (lost tracks count too: a detection missed for a frame must not leave the other box as "the only one")
        Track only = fitting.size() == 1 && tentative.isEmpty() ? fitting.get(0) : null;
        if (only != null && unbound.contains(only)) {
            List<String> rivals = rivals(e, only, tags);
            if (rivals.isEmpty() && only.seen() && !contested.contains(only.id()) && whereRead(e, only) && coveredByRead(only)) {
                bind(t, e.epc(), only.id(), BindingRule.MODULE, "the only track that fits, and the only EPC that fits it");
                return null;
            }
            why.add("module: " + (rivals.isEmpty() ? "track " + only.id() + (!only.seen() ? " not seen now" : contested.contains(only.id()) ? " contested"
                    : !coveredByRead(only) ? " appeared after the last read" : " outside the zones that read it")
                    : "EPCs " + rivals + " fit track " + only.id() + " too"));
        } else {
            why.add("module: " + (fitting.size() + tentative.size()) + " tracks fit");
        }
        // zone: read only on antennas whose zones hold exactly one unbound fitting track
        if (!zones.isEmpty()) {
            String z = zoneRule(t, e, tags, live, contested);
            if (z == null) return null;
            why.add("zone: " + z);
        }
        // arrival: the birth of exactly one unbound fitting track within the window, no other candidate
        if (t - e.arrivedAt() <= cfg.arrivalWindowS()) {
            List<Track> born = new ArrayList<>(), others = new ArrayList<>(tentative);
            for (Track tr : unbound) {
                if (!Double.isNaN(tr.bornAt()) && Math.abs(tr.bornAt() - e.arrivedAt()) <= cfg.arrivalWindowS()) born.add(tr);
                else others.add(tr);
            }
            if (born.size() == 1 && others.isEmpty()) {
                Track c = born.get(0);
                List<String> rivals = unboundRivals(e, c, tags, live);
                if (rivals.isEmpty() && c.seen() && !contested.contains(c.id()) && whereRead(e, c) && coveredByRead(c)) {
                    bind(t, e.epc(), c.id(), BindingRule.ARRIVAL, String.format(Locale.ROOT,
                            "track %d born %.2f s from the arrival, the only candidate", c.id(), c.bornAt() - e.arrivedAt()));
                    return null;
                }
                why.add("arrival: " + (rivals.isEmpty() ? "track " + c.id() + (!c.seen() ? " not seen now" : contested.contains(c.id()) ? " contested"
                        : !coveredByRead(c) ? " appeared after the last read" : " outside the zones that read it")
                        : "EPCs " + rivals + " may be that box too"));
            } else {
                why.add(String.format(Locale.ROOT, "arrival: %d tracks born within %.1f s of it (%s), %d other unbound (%s)",
                        born.size(), cfg.arrivalWindowS(), ids(born), others.size(), ids(others)));
            }
        } else {
            why.add(String.format(Locale.ROOT, "arrival: more than %.1f s ago", cfg.arrivalWindowS()));
        }
        return why.toString();
    }

    private String zoneRule(double t, FieldTag e, Map<String, FieldTag> tags, Map<Long, Track> live, Set<Long> contested) {
        if (e.antennas().isEmpty()) return "no antenna reported";
        for (int a : e.antennas()) if (zones.zone(a) == null) return "antenna " + a + " has no zone";
        List<Track> in = new ArrayList<>();
        for (Track tr : live.values())
            if (tr.fits(e.box()) && !byTrack.containsKey(tr.id()) && zones.maybeInAny(e.antennas(), tr.x(), tr.y())) in.add(tr);
        String where = "antennas " + e.antennas();
        if (in.size() != 1) return String.format(Locale.ROOT, "the zones of %s hold %d unbound fitting tracks (%s)", where, in.size(), ids(in));
        Track c = in.get(0);
        if (c.state() == TrackState.TENTATIVE || !c.seen() || contested.contains(c.id()))
            return "track " + c.id() + " is " + (contested.contains(c.id()) ? "contested" : c.state() == TrackState.TENTATIVE ? "not born yet" : "not seen now");
        if (!whereRead(e, c))
            return String.format(Locale.ROOT, "track %d is on the edge of the zones (within %.0f mm): it may not be read at all", c.id(), AntennaZones.EDGE_M * 1000);
        ZoneMemo m = zoneMemo.get(c.id());
        if (!coveredByRead(c)) return "track " + c.id() + " appeared after the last read";
        if (m == null || m.since > e.readAt() - cfg.zoneSettleS())
            return String.format(Locale.ROOT, "track %d changed zones after the last read", c.id());
        List<String> rivals = new ArrayList<>();
        for (FieldTag o : tags.values()) {
            if (o.epc().equals(e.epc()) || seenBound(o.epc(), live)) continue;
            if (o.box() != null && !c.fits(o.box())) continue;
            if (o.antennas().isEmpty() || !Collections.disjoint(o.antennas(), m.antennas)) rivals.add(o.epc());
        }
        if (!rivals.isEmpty()) return "EPCs " + rivals + " may be track " + c.id() + " too";
        bind(t, e.epc(), c.id(), BindingRule.ZONE, String.format(Locale.ROOT, "read only on %s, whose zones hold only track %d", where, c.id()));
        return null;
    }

    /**
     * With zones, a tag can only be where an antenna that read it covers: a track elsewhere is some
     * other box (one outside every zone is read by no antenna, so its tag may be missing from the field; so may one
     * within {@link AntennaZones#EDGE_M} of the covered area's edge).
     */
    private boolean whereRead(FieldTag e, Track tr) {
        return zones.isEmpty() || zones.inAny(e.antennas(), tr.x(), tr.y()) && zones.surelyRead(tr.x(), tr.y());
    }

    /**
     * A read has been made since the track appeared (and, with zones, since it entered the zones it
     * is in): had its box a tag in range, the field would hold it.
     */
    boolean coveredByRead(Track tr) {
        if (tr.firstSeenAt() > lastReadAt - cfg.readLagS()) return false;
        if (zones.isEmpty()) return true;
        ZoneMemo m = zoneMemo.get(tr.id());
        return m != null && m.since <= lastReadAt - cfg.readLagS();
    }

    /** Other EPCs in the field (bound or not) whose box fits the track, or whose box is not known yet. */
    private static List<String> rivals(FieldTag e, Track tr, Map<String, FieldTag> tags) {
        List<String> r = new ArrayList<>();
        for (FieldTag o : tags.values())
            if (!o.epc().equals(e.epc()) && (o.box() == null || tr.fits(o.box()))) r.add(o.epc());
        return r;
    }

    /**
     * Other EPCs whose box may be this track: unbound ones that fit it (or whose box is not known
     * yet), and bound ones whose track is not seen now (their box may have come back elsewhere).
     */
    private List<String> unboundRivals(FieldTag e, Track tr, Map<String, FieldTag> tags, Map<Long, Track> live) {
        List<String> r = new ArrayList<>();
        for (FieldTag o : tags.values())
            if (!o.epc().equals(e.epc()) && !seenBound(o.epc(), live) && (o.box() == null || tr.fits(o.box()))) r.add(o.epc());
        return r;
    }

    private boolean seenBound(String epc, Map<Long, Track> live) {
        Bound b = byEpc.get(epc);
        if (b == null || heldSince.containsKey(b.track)) return false; // a held binding is in doubt: its box may be elsewhere
        Track tr = live.get(b.track);
        return tr != null && tr.seen();
    }

    private static String ids(List<Track> ts) {
        StringJoiner j = new StringJoiner(", ");
        for (Track t : ts) j.add(Long.toString(t.id()));
        return j.toString();
    }

    private void bind(double t, String epc, long track, BindingRule rule, String reason) {
        if (byEpc.containsKey(epc) || byTrack.containsKey(track)) throw new IllegalStateException("double binding " + epc + " / " + track);
        Bound b = new Bound(epc, track, rule);
        byEpc.put(epc, b);
        byTrack.put(track, b);
        events.add(new BindingEvent(t, BindingEvent.Kind.BOUND, epc, track, rule, reason));
    }

    private void unbind(double t, Bound b, String reason) {
        byEpc.remove(b.epc);
        byTrack.remove(b.track);
        events.add(new BindingEvent(t, BindingEvent.Kind.UNBOUND, b.epc, b.track, b.rule, reason));
    }

    private void unbindTrack(double t, long track, String reason) {
        Bound b = byTrack.get(track);
        if (b != null) unbind(t, b, reason);
    }

    /** The current bindings, EPC → track id. */
    public Map<String, Long> bindings() {
        Map<String, Long> m = new LinkedHashMap<>();
        byEpc.forEach((k, v) -> m.put(k, v.track));
        return m;
    }
}

package org.autoid.pose.core.track;

import org.autoid.pose.core.geometry.BoxDimensions;

import java.util.ArrayList;
import java.util.Collections;
import java.util.Comparator;
import java.util.List;
import java.util.Locale;
import java.util.Set;

/**
 * Marker tracks across frames in table coordinates, matched by gated nearest neighbour with a
 * constant-velocity motion model. Per frame, in this order:
 * <ol>
 * <li>tracks followed until a moment ago take the nearest sighting of the same side and a fitting
 *     box class inside their gate ({@link TrackerConfig#gateM}), nearest pairs first;</li>
 * <li>tentative tracks take theirs;</li>
 * <li>lost tracks (unseen longer than {@code followS}) take a remaining sighting only when the
 *     match is unique both ways inside their grown gate (a box moved under a hand), else none; a
 *     track unseen no longer than {@code briefMissS} whose marker is back inside its follow gate was
 *     only missed: it is followed on, not re-acquired;</li>
 * <li>the rest start tentative tracks.</li>
 * </ol>
 * A tentative track is born after k sightings; a lost one dies after the timeout. A sighting inside
 * the gates of two followed tracks, or a followed track with two sightings in its gate, is a
 * {@link TrackFrame.Contest}: the binder then keeps neither identity. Pure and single-threaded:
 * time comes in with each frame (seconds, any origin, not decreasing).
 */
public final class Tracker {
    private final TrackerConfig cfg;
    private final List<T> tracks = new ArrayList<>();
    private long nextId = 1;
    private double lastTime = Double.NEGATIVE_INFINITY;

    public Tracker(TrackerConfig cfg) {
        this.cfg = cfg;
    }

    public Tracker() {
        this(TrackerConfig.DEFAULT);
    }

    public TrackerConfig config() {
        return cfg;
    }

    /** Where the motion model puts the track at time {@code t}. */
    public double[] predict(Track tr, double t) {
        double e = Math.min(Math.max(0, t - tr.lastSeenAt()), 0.5); // velocity trusted for half a second
        return new double[] {tr.x() + tr.vx() * e, tr.y() + tr.vy() * e};
    }

    /** The gate radius of a track unseen since {@code lastSeenAt}, at time {@code t}. */
    public double gate(double lastSeenAt, double t) {
        double e = t - lastSeenAt;
        if (e <= cfg.followS()) return cfg.gateM();
        return Math.min(cfg.maxGateM(), cfg.gateM() + cfg.lostSpeedMps() * e);
    }

    public TrackFrame update(double t, List<Sighting> sightings) {
        if (t < lastTime) throw new IllegalArgumentException(String.format(Locale.ROOT, "frame time went back: %.6f after %.6f", t, lastTime));
        lastTime = t;
        int m = sightings.size();
        boolean[] used = new boolean[m];
        List<Long> births = new ArrayList<>(), deaths = new ArrayList<>();
        List<TrackFrame.Contest> contests = new ArrayList<>();
        for (T tr : tracks) tr.sighting = -1;

        // 1. followed tracks, nearest pairs first
        List<T> followed = new ArrayList<>();
        for (T tr : tracks) if (tr.state.live() && t - tr.lastSeenAt <= cfg.followS()) followed.add(tr);
        greedy(followed, sightings, used, t);
        for (T tr : followed) {
            double[] p = tr.predict(t);
            double g = gate(tr.lastSeenAt, t);
            for (int s = 0; s < m; s++) {
                Sighting si = sightings.get(s);
                if (!compatible(tr, si) || si.distance(p[0], p[1]) > g) continue;
                if (tr.sighting >= 0 && s != tr.sighting)
                    contests.add(new TrackFrame.Contest(tr.id, owner(followed, s), String.format(Locale.ROOT,
                            "track %d has two markers in its %.0f mm gate", tr.id, g * 1000)));
            }
        }
        for (int s = 0; s < m; s++) {
            List<T> in = new ArrayList<>();
            Sighting si = sightings.get(s);
            for (T tr : followed) {
                double[] p = tr.predict(t);
                if (compatible(tr, si) && si.distance(p[0], p[1]) <= gate(tr.lastSeenAt, t)) in.add(tr);
            }
            for (int i = 1; i < in.size(); i++)
                contests.add(new TrackFrame.Contest(in.get(0).id, in.get(i).id, String.format(Locale.ROOT,
                        "one marker at %.3f, %.3f m lies in the gates of tracks %d and %d", si.x(), si.y(), in.get(0).id, in.get(i).id)));
        }

        // 2. tentative tracks keep what they follow (a lost track must not take over a marker already followed)
        List<T> tentative = new ArrayList<>();
        for (T tr : tracks) if (tr.state == TrackState.TENTATIVE && t - tr.lastSeenAt <= cfg.followS()) tentative.add(tr);
        greedy(tentative, sightings, used, t);

        // 3. lost tracks: unique matches both ways only, among sightings no track follows (a marker that appears)
        List<T> lost = new ArrayList<>();
        // (every live track unseen longer than followS: one not yet marked lost — followed in the last frame, missed in this
        // gap — fell through every pass before, and its marker started a new track: a rebirth out of one missed detection)
        for (T tr : tracks) if (tr.state.live() && t - tr.lastSeenAt > cfg.followS()) lost.add(tr);
        int[] claim = new int[m];
        int[] pick = new int[lost.size()];
        for (int i = 0; i < lost.size(); i++) {
            T tr = lost.get(i);
            double[] p = tr.predict(t);
            double g = gate(tr.lastSeenAt, t);
            pick[i] = -1;
            int n = 0;
            for (int s = 0; s < m; s++) {
                if (used[s] || !compatible(tr, sightings.get(s)) || sightings.get(s).distance(p[0], p[1]) > g) continue;
                claim[s]++;
                pick[i] = s;
                n++;
            }
            if (n > 1) pick[i] = -2;
        }
        for (int i = 0; i < lost.size(); i++) {
            int s = pick[i];
            if (s >= 0 && claim[s] == 1) {
                T tr = lost.get(i);
                Sighting si = sightings.get(s);
                double[] p = tr.predict(t);
                // a brief miss, the marker back inside the follow gate: followed on (no re-acquisition, nothing held)
                boolean brief = t - tr.lastSeenAt <= cfg.briefMissS()
                        && Math.min(si.distance(p[0], p[1]), si.distance(tr.x, tr.y)) <= cfg.gateM();
                double from = tr.lastSeenAt;
                tr.take(si, s, t);
                if (!brief) {
                    tr.lostFrom = from;
                    tr.reacquiredAt = t;
                }
                tr.state = TrackState.CONFIRMED;
                used[s] = true;
            }
        }

        // 4. the rest start tentative tracks
        for (int s = 0; s < m; s++) {
            if (used[s]) continue;
            T tr = new T(nextId++, sightings.get(s), s, t);
            tracks.add(tr);
        }

        // births, losses, deaths
        List<Track> out = new ArrayList<>(tracks.size());
        for (var it = tracks.iterator(); it.hasNext(); ) {
            T tr = it.next();
            double unseen = t - tr.lastSeenAt;
            if (tr.state == TrackState.TENTATIVE) {
                if (tr.sighting >= 0 && tr.hits >= cfg.birthSightings()) {
                    tr.state = TrackState.CONFIRMED;
                    tr.bornAt = t;
                    births.add(tr.id);
                } else if (unseen > cfg.followS()) {
                    it.remove(); // never born: a flicker, not a box
                    continue;
                }
            } else if (tr.sighting < 0) {
                if (unseen > cfg.timeoutS()) {
                    tr.state = TrackState.DEAD;
                    deaths.add(tr.id);
                    out.add(tr.snapshot());
                    it.remove();
                    continue;
                }
                if (unseen > cfg.followS()) tr.state = TrackState.LOST;
            }
            out.add(tr.snapshot());
        }
        return new TrackFrame(t, out, births, deaths, contests);
    }

    private static long owner(List<T> ts, int s) {
        for (T tr : ts) if (tr.sighting == s) return tr.id;
        return -1;
    }

    private void greedy(List<T> ts, List<Sighting> sightings, boolean[] used, double t) {
        record Pair(T tr, int s, double d) {}
        List<Pair> pairs = new ArrayList<>();
        for (T tr : ts) {
            double[] p = tr.predict(t);
            double g = gate(tr.lastSeenAt, t);
            for (int s = 0; s < sightings.size(); s++) {
                if (used[s] || !compatible(tr, sightings.get(s))) continue;
                // The motion model's prediction, or the box stopped where it was last seen (a hand stops
                // it; a stalled camera delivers less motion than the clock says): the nearer of the two.
                double d = Math.min(sightings.get(s).distance(p[0], p[1]), sightings.get(s).distance(tr.x, tr.y));
                if (d <= g) pairs.add(new Pair(tr, s, d));
            }
        }
        pairs.sort(Comparator.comparingDouble(Pair::d));
        for (Pair pr : pairs) {
            if (used[pr.s] || pr.tr.sighting >= 0) continue;
            pr.tr.take(sightings.get(pr.s), pr.s, t);
            used[pr.s] = true;
        }
    }

    /** Same side up, and some box class both fit (or neither fits any: unknown boxes still get tracks). */
    private static boolean compatible(T tr, Sighting s) {
        if (tr.side != s.side()) return false;
        if (tr.fits.isEmpty() && s.fits().isEmpty()) return true;
        return !Collections.disjoint(tr.fits, s.fits());
    }

    /** The live tracks now (no dead ones). */
    public List<Track> tracks() {
        List<Track> out = new ArrayList<>();
        for (T tr : tracks) out.add(tr.snapshot());
        return out;
    }

    private final class T {
        final long id;
        TrackState state = TrackState.TENTATIVE;
        double x, y, vx, vy, yaw, module, firstSeenAt, bornAt = Double.NaN, lastSeenAt, reacquiredAt = Double.NaN, lostFrom = Double.NaN;
        int side, hits, sighting;
        Set<BoxDimensions> fits;

        T(long id, Sighting s, int idx, double t) {
            this.id = id;
            x = s.x();
            y = s.y();
            side = s.side();
            yaw = s.yawDeg();
            module = s.moduleM();
            fits = s.fits();
            firstSeenAt = lastSeenAt = t;
            hits = 1;
            sighting = idx;
        }

        double[] predict(double t) {
            double e = Math.min(Math.max(0, t - lastSeenAt), 0.5);
            return new double[] {x + vx * e, y + vy * e};
        }

        void take(Sighting s, int idx, double t) {
            double e = t - lastSeenAt;
            if (e > 1e-6) {
                // The measured velocity, smoothed (an alpha-beta filter with alpha = 1: the marker's
                // position is measured to a millimetre, its velocity is what needs smoothing).
                double mvx = (s.x() - x) / e, mvy = (s.y() - y) / e;
                double w = e > cfg.followS() ? 1 : 0.5;
                vx = (1 - w) * vx + w * mvx;
                vy = (1 - w) * vy + w * mvy;
                double sp = Math.hypot(vx, vy);
                if (sp > cfg.maxSpeedMps()) {
                    vx *= cfg.maxSpeedMps() / sp;
                    vy *= cfg.maxSpeedMps() / sp;
                }
            }
            x = s.x();
            y = s.y();
            yaw = s.yawDeg();
            module = s.moduleM();
            fits = s.fits();
            lastSeenAt = t;
            hits++;
            sighting = idx;
        }

        Track snapshot() {
            return new Track(id, state, x, y, vx, vy, side, yaw, module, fits, firstSeenAt, bornAt, lastSeenAt, reacquiredAt, lostFrom, sighting);
        }
    }
}

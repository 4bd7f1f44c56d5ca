package org.autoid.pose.core.track;

import org.autoid.pose.core.geometry.BoxDimensions;
import org.junit.jupiter.api.Test;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Set;

import static org.assertj.core.api.Assertions.assertThat;

/** The tracker's life cycle and each binding rule, one situation at a time. */
class TrackerBinderTest {
    static final BoxDimensions BOX = new BoxDimensions(0.10, 0.05, 0.05, 0.005);
    static final BoxDimensions BIG = new BoxDimensions(0.16, 0.09, 0.05, 0.009);
    static final AntennaZones ZONES = new AntennaZones(Map.of(1, new Zone.Circle(-0.05, 0, 0.08), 2, new Zone.Circle(0.15, 0, 0.08)));
    static final double DT = 1 / 30.0;

    static Sighting at(double x, double y, int i) {
        return new Sighting(x, y, 1, 0, BOX.module(), Set.of(BOX), i);
    }

    static List<Sighting> sightings(double[]... xy) {
        List<Sighting> out = new ArrayList<>();
        for (double[] p : xy) out.add(at(p[0], p[1], out.size()));
        return out;
    }

    @Test
    void trackIsBornAfterKSightingsSurvivesAOneSecondHandAndDiesAfterTheTimeout() {
        Tracker tr = new Tracker();
        TrackFrame f = null;
        for (int i = 0; i < 3; i++) f = tr.update(i * DT, sightings(new double[] {0.05, 0}));
        assertThat(f.births()).hasSize(1);
        long id = f.births().get(0);
        assertThat(f.track(id).state()).isEqualTo(TrackState.CONFIRMED);
        double t = 2 * DT;
        for (int i = 0; i < 30; i++) f = tr.update(t += DT, List.of()); // a hand for one second
        assertThat(f.track(id).state()).isEqualTo(TrackState.LOST);
        f = tr.update(t += DT, sightings(new double[] {0.055, 0.003})); // moved a little under the hand
        assertThat(f.track(id).seen()).isTrue();
        assertThat(f.track(id).reacquiredAt()).isEqualTo(t);
        List<Long> deaths = new ArrayList<>();
        for (int i = 0; i < 70; i++) deaths.addAll(tr.update(t += DT, List.of()).deaths());
        assertThat(deaths).containsExactly(id);
        assertThat(tr.tracks()).isEmpty();
    }

    @Test
    void crossingBoxesKeepTheirTracks() {
        Tracker tr = new Tracker();
        Map<Long, Double> startX = new java.util.HashMap<>();
        TrackFrame f = null;
        // two boxes on crossing diagonals, passing the crossing 0.5 s apart at 0.12 m/s
        for (int i = 0; i <= 90; i++) {
            double t = i * DT;
            double ax = -0.1 + 0.12 * t, ay = -0.1 + 0.12 * t;
            double bx = -0.1 + 0.12 * (t + 0.5), by = 0.1 - 0.12 * (t + 0.5);
            f = tr.update(t, sightings(new double[] {ax, ay}, new double[] {bx, by}));
            if (i == 5) for (Track k : f.tracks()) startX.put(k.id(), k.y());
        }
        assertThat(f.tracks()).hasSize(2);
        for (Track k : f.tracks()) {
            double start = startX.get(k.id());
            assertThat(Math.signum(k.vy())).isEqualTo(start < 0 ? 1.0 : -1.0); // each track kept its own box's heading
        }
        assertThat(f.contests()).isEmpty();
    }

    @Test
    void oneBoxIsBoundByModuleAndTwoBoxClassesByModuleEach() {
        Tracker tr = new Tracker();
        Binder b = new Binder(BinderConfig.DEFAULT, tr, AntennaZones.NONE);
        BinderFrame bf = null;
        for (int i = 0; i < 5; i++) {
            List<Sighting> s = List.of(at(0, 0, 0), new Sighting(0.15, 0, 1, 0, BIG.module(), Set.of(BIG), 1));
            bf = b.update(tr.update(i * DT, s), List.of(FieldTag.of("A", BOX, 0), FieldTag.of("B", BIG, 0)), i * DT);
        }
        assertThat(bf.tag("A").rule()).isEqualTo(BindingRule.MODULE);
        assertThat(bf.tag("B").rule()).isEqualTo(BindingRule.MODULE);
        assertThat(bf.tag("A").trackId()).isNotEqualTo(bf.tag("B").trackId());
    }

    @Test
    void twoIdenticalBoxesPlacedTogetherWithoutZonesAreAmbiguousWithTheReason() {
        Tracker tr = new Tracker();
        Binder b = new Binder(BinderConfig.DEFAULT, tr, AntennaZones.NONE);
        BinderFrame bf = null;
        for (int i = 0; i < 10; i++)
            bf = b.update(tr.update(i * DT, sightings(new double[] {-0.05, 0}, new double[] {0.15, 0})),
                    List.of(FieldTag.of("A", BOX, 0.05), FieldTag.of("B", BOX, 0.05)), 0.1 + i * DT);
        for (String e : List.of("A", "B")) {
            assertThat(bf.tag(e).bound()).isFalse();
            assertThat(bf.tag(e).candidates()).hasSize(2);
            assertThat(bf.tag(e).reason()).contains("module: 2 tracks fit").contains("arrival: 2 tracks born");
        }
    }

    @Test
    void zonesBindTwoIdenticalBoxesOnDifferentZonesAndNotInTheSameZoneUntilOneLeaves() {
        Tracker tr = new Tracker();
        Binder b = new Binder(BinderConfig.DEFAULT, tr, ZONES);
        BinderFrame bf = null;
        double t = 0;
        // different zones, placed within one poll
        for (int i = 0; i < 30; i++, t += DT)
            bf = b.update(tr.update(t, sightings(new double[] {-0.05, 0.01}, new double[] {0.15, -0.01})),
                    List.of(new FieldTag("A", BOX, 0.25, Set.of(1), 0.25 + Math.floor(t / 0.25) * 0.25 - 0.25),
                            new FieldTag("B", BOX, 0.25, Set.of(2), 0.25 + Math.floor(t / 0.25) * 0.25 - 0.25)), Math.floor(t / 0.25) * 0.25);
        assertThat(bf.tag("A").rule()).isEqualTo(BindingRule.ZONE);
        assertThat(bf.tag("B").rule()).isEqualTo(BindingRule.ZONE);
        long aTrack = bf.tag("A").trackId();
        assertThat(tr.tracks().stream().filter(k -> k.id() == aTrack).findFirst().orElseThrow().x()).isLessThan(0);

        // same zone: ambiguous until one leaves it
        Tracker tr2 = new Tracker();
        Binder b2 = new Binder(BinderConfig.DEFAULT, tr2, ZONES);
        t = 0;
        BinderFrame g = null;
        for (int i = 0; i < 30; i++, t += DT) {
            double r = Math.floor(t / 0.25) * 0.25;
            g = b2.update(tr2.update(t, sightings(new double[] {-0.09, 0.03}, new double[] {-0.01, -0.03})),
                    List.of(new FieldTag("A", BOX, -3, Set.of(1), r), new FieldTag("B", BOX, -3, Set.of(1), r)), r);
        }
        assertThat(g.tag("A").bound()).isFalse();
        assertThat(g.tag("A").reason()).contains("zone: the zones of antennas [1] hold 2 unbound fitting tracks");
        // B slides into zone 2 at 0.2 m/s; the reads follow it
        double bx = -0.01;
        for (int i = 0; i < 60; i++, t += DT) {
            bx = Math.min(0.15, bx + 0.2 * DT);
            double r = Math.floor(t / 0.25) * 0.25;
            boolean bInZone2 = ZONES.zone(2).contains(bx, -0.03) && !ZONES.zone(1).contains(bx, -0.03);
            g = b2.update(tr2.update(t, sightings(new double[] {-0.09, 0.03}, new double[] {bx, -0.03})),
                    List.of(new FieldTag("A", BOX, -3, Set.of(1), r), new FieldTag("B", BOX, -3, bInZone2 ? Set.of(2) : Set.of(1), r)), r);
        }
        assertThat(g.tag("B").rule()).isEqualTo(BindingRule.ZONE);
        assertThat(g.tag("A").rule()).isEqualTo(BindingRule.ZONE);
        long bTrack = g.tag("B").trackId();
        assertThat(tr2.tracks().stream().filter(k -> k.id() == bTrack).findFirst().orElseThrow().x()).isGreaterThan(0.1);
    }

    @Test
    void departureUnbindsWithItsReasonAndTooCloseUnbindsBoth() {
        Tracker tr = new Tracker();
        Binder b = new Binder(new BinderConfig(2, 0.03, 0.3, 0.02), tr, new AntennaZones(Map.of()));
        BinderFrame bf = null;
        double t = 0;
        for (int i = 0; i < 5; i++, t += DT) bf = b.update(tr.update(t, sightings(new double[] {0, 0})), List.of(FieldTag.of("A", BOX, 0)), t);
        assertThat(bf.tag("A").rule()).isEqualTo(BindingRule.MODULE);
        b.departing("A", "reader offline");
        bf = b.update(tr.update(t, sightings(new double[] {0, 0})), List.of(), t);
        assertThat(bf.events()).singleElement().satisfies(e -> {
            assertThat(e.kind()).isEqualTo(BindingEvent.Kind.UNBOUND);
            assertThat(e.reason()).isEqualTo("reader offline");
        });

        // two boxes of different classes, bound by module, then one marker passes over the other (a box lifted across)
        Tracker tr2 = new Tracker();
        Binder b2 = new Binder(BinderConfig.DEFAULT, tr2, AntennaZones.NONE);
        t = 0;
        List<BindingEvent> ev = new ArrayList<>();
        double x = 0.2;
        for (int i = 0; i < 60; i++, t += DT) {
            if (i > 10) x = Math.max(0.02, x - 0.3 * DT);
            List<Sighting> s = List.of(at(0, 0, 0), new Sighting(x, 0, 1, 0, BIG.module(), Set.of(BIG), 1));
            ev.addAll(b2.update(tr2.update(t, s), List.of(FieldTag.of("A", BOX, 0), FieldTag.of("B", BIG, 0)), t).events());
        }
        assertThat(ev).anySatisfy(e -> assertThat(e.reason()).contains("too close to keep apart"));
    }

    @Test
    void aFlippedBoxRebornInsideTheGateInheritsItsBindingAfterTheNextRead() {
        Tracker tr = new Tracker();
        Binder b = new Binder(BinderConfig.DEFAULT, tr, AntennaZones.NONE);
        List<FieldTag> field = List.of(FieldTag.of("A", BOX, 0));
        BinderFrame bf = null;
        double t = 0;
        for (int i = 0; i < 5; i++, t += DT) bf = b.update(tr.update(t, sightings(new double[] {0, 0})), field, t);
        long first = bf.tag("A").trackId();
        for (int i = 0; i < 12; i++, t += DT) b.update(tr.update(t, List.of()), field, 0.1); // lifted and turned over
        double reborn = t;
        for (int i = 0; i < 4; i++, t += DT)
            bf = b.update(tr.update(t, List.of(new Sighting(0.01, 0, 2, 0, BOX.module(), Set.of(BOX), 0))), field, 0.1);
        assertThat(bf.tag("A").trackId()).isNotEqualTo(first);
        assertThat(bf.tag("A").held()).isTrue(); // no read since it came back
        bf = b.update(tr.update(t, List.of(new Sighting(0.01, 0, 2, 0, BOX.module(), Set.of(BOX), 0))), field, t);
        assertThat(bf.tag("A").reportable()).isTrue();
        assertThat(reborn).isGreaterThan(0);
    }

    /**
     * One box in the window at a low frame rate (7 frames/s: a loaded machine, or the window's 8): one
     * missed detection leaves the track unseen longer than the follow time. Its marker must go back to
     * the same track, bound and reportable in that frame — not start a new track (it used to fall
     * between the follow and lost passes) that is born two frames later and held until a read.
     */
    @Test
    void oneMissedDetectionAtALowFrameRateKeepsTheTrackAndItsBindingReportable() {
        for (double fps : new double[] {7, 8, 12}) {
            Tracker tr = new Tracker();
            Binder b = new Binder(BinderConfig.DEFAULT, tr, AntennaZones.NONE);
            List<FieldTag> field = List.of(FieldTag.of("A", BOX, 0));
            long first = -1;
            for (int i = 0; i < 40; i++) {
                double t = i * 1.15 / fps; // frames a little late, as on a loaded machine
                double lastRead = Math.floor(t / 0.25) * 0.25;
                boolean miss = i == 20 || i == 30 || i == 31 && fps == 12;
                TrackFrame f = tr.update(t, miss ? List.of() : sightings(new double[] {0.05 + 0.002 * Math.sin(i), 0}));
                TagBinding tb = b.update(f, field, lastRead).tag("A");
                if (i == 5) first = tb.trackId();
                if (i < 5) continue;
                assertThat(f.tracks()).as("fps %.0f frame %d", fps, i).hasSize(1);
                assertThat(tb.trackId()).as("fps %.0f frame %d", fps, i).isEqualTo(first);
                assertThat(tb.reportable()).as("fps %.0f frame %d: %s", fps, i, tb.reason()).isTrue();
            }
        }
    }

    /** A real loss stays one: the track back after a one-second hand, 40 mm from where it was, is held until a read. */
    @Test
    void aTrackBackAfterALongerLossIsStillHeldUntilARead() {
        Tracker tr = new Tracker();
        Binder b = new Binder(BinderConfig.DEFAULT, tr, AntennaZones.NONE);
        List<FieldTag> field = List.of(FieldTag.of("A", BOX, 0));
        double t = 0;
        for (int i = 0; i < 10; i++, t += DT) b.update(tr.update(t, sightings(new double[] {0, 0})), field, t);
        for (int i = 0; i < 20; i++, t += DT) b.update(tr.update(t, List.of()), field, 0.2); // 0.67 s under a hand
        TagBinding tb = b.update(tr.update(t, sightings(new double[] {0.04, 0})), field, 0.2).tag("A");
        assertThat(tb.bound()).isTrue();
        assertThat(tb.held()).isTrue();
        // a brief miss (0.4 s) with the marker back inside the follow gate is not held
        Tracker tr2 = new Tracker();
        Binder b2 = new Binder(BinderConfig.DEFAULT, tr2, AntennaZones.NONE);
        t = 0;
        for (int i = 0; i < 10; i++, t += DT) b2.update(tr2.update(t, sightings(new double[] {0, 0})), field, t);
        for (int i = 0; i < 12; i++, t += DT) b2.update(tr2.update(t, List.of()), field, 0.2);
        tb = b2.update(tr2.update(t, sightings(new double[] {0.01, 0})), field, 0.2).tag("A");
        assertThat(tb.reportable()).isTrue();
    }

    /**
     * A bound track A is missed; another marker B (a box of the class whose tag is not in the field)
     * is born inside A's grown gate and inherits A's EPC, held; then A's own marker is back within the
     * brief-miss time inside its follow gate (followed on, not re-acquired). A came back: B must lose
     * the EPC it inherited, even though no re-acquisition was flagged.
     */
    @Test
    void anHeirLosesTheBindingWhenTheLostTrackIsFollowedOnAfterABriefMiss() {
        Tracker tr = new Tracker();
        Binder b = new Binder(BinderConfig.DEFAULT, tr, AntennaZones.NONE);
        List<FieldTag> field = List.of(FieldTag.of("A", BOX, 0));
        double t = 0;
        BinderFrame bf = null;
        for (int i = 0; i < 10; i++, t += DT) bf = b.update(tr.update(t, sightings(new double[] {0, 0})), field, t);
        long a = bf.tag("A").trackId();
        double lastA = t - DT;
        // A unseen; B shows 38 mm away after 0.2 s and is born after three sightings, A lost by then
        while (t - lastA < 0.2) { b.update(tr.update(t, List.of()), field, 0.2); t += DT; }
        long heir = -1;
        for (int i = 0; i < 4; i++, t += DT) {
            bf = b.update(tr.update(t, sightings(new double[] {0.038, 0})), field, 0.2);
            if (bf.tag("A").trackId() != a) heir = bf.tag("A").trackId();
        }
        assertThat(heir).as("B inherited A's EPC (held)").isPositive();
        assertThat(t - lastA).isLessThan(0.5);
        // A's marker back where it was: a brief miss
        bf = b.update(tr.update(t, sightings(new double[] {0, 0}, new double[] {0.038, 0})), field, 0.2);
        assertThat(tr.tracks().stream().filter(k -> k.id() == a).findFirst().orElseThrow().seen()).isTrue();
        assertThat(bf.tag("A").trackId()).isNotEqualTo(heir);
    }
}

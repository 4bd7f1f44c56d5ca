package org.autoid.pose.core.track;

import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.Combinators;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;
import net.jqwik.api.constraints.IntRange;
import org.autoid.pose.core.autoid.Epc;
import org.autoid.pose.core.geometry.BoxDimensions;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;

import static org.assertj.core.api.Assertions.assertThat;

/**
 * Random scripts of arrivals, moves (several boxes at once, so paths cross), occlusions by a hand,
 * flips and departures, with identical boxes, with and without antenna zones: the binder never
 * gives a box's marker another box's EPC. The world keeps what is physical: boxes at least 0.09 m
 * apart (they cannot overlap), at most 0.15 m/s, at most 0.05 m/s while a hand hides them, and no
 * box put down where another was lifted less than a second before (a hand has to bring it).
 */
class NoSwapProperties {
    sealed interface Action permits Arrive, Move, Occlude, Flip, Depart, Wait {}

    record Arrive(int box, double x, double y) implements Action {}

    record Move(int box, double headingDeg, double speed, double durS) implements Action {}

    record Occlude(int box, double durS) implements Action {}

    record Flip(int box) implements Action {}

    record Depart(int box) implements Action {}

    record Wait(double durS) implements Action {}

    static final BoxDimensions BOX = new BoxDimensions(0.10, 0.05, 0.05, 0.005);
    static final AntennaZones TWO_ZONES = new AntennaZones(Map.of(1, new Zone.Circle(-0.03, 0, 0.11), 2, new Zone.Circle(0.13, 0, 0.11)));

    @Provide
    Arbitrary<List<Action>> scripts() {
        Arbitrary<Integer> box = Arbitraries.integers().between(0, 4);
        Arbitrary<Action> arrive = Combinators.combine(box, Arbitraries.doubles().between(-0.12, 0.22), Arbitraries.doubles().between(-0.11, 0.11))
                .as(Arrive::new);
        Arbitrary<Action> move = Combinators.combine(box, Arbitraries.doubles().between(0, 360), Arbitraries.doubles().between(0.01, 0.15),
                Arbitraries.doubles().between(0.2, 3)).as(Move::new);
        Arbitrary<Action> occlude = Combinators.combine(box, Arbitraries.doubles().between(0.1, 1.0)).as(Occlude::new);
        Arbitrary<Action> flip = box.map(Flip::new);
        Arbitrary<Action> depart = box.map(Depart::new);
        Arbitrary<Action> wait = Arbitraries.doubles().between(0.05, 2).map(Wait::new);
        return Arbitraries.frequencyOf(
                net.jqwik.api.Tuple.of(4, arrive), net.jqwik.api.Tuple.of(5, move), net.jqwik.api.Tuple.of(2, occlude),
                net.jqwik.api.Tuple.of(1, flip), net.jqwik.api.Tuple.of(1, depart), net.jqwik.api.Tuple.of(5, wait)).list().ofMinSize(5).ofMaxSize(40);
    }

    @Property(tries = 300)
    void randomScriptsNeverSwap(@ForAll("scripts") List<Action> script, @ForAll boolean zones, @ForAll @IntRange(max = 8) int missPercent,
                                @ForAll long seed, @ForAll boolean stationLag, @ForAll boolean readOnSight) {
        // stationLag: the station's binder (reads stamped by their request, 5 ms lag); this world's reads are instants
        Referee ref = run(script, zones ? TWO_ZONES : AntennaZones.NONE, missPercent / 100.0, seed,
                stationLag ? BinderConfig.STATION : BinderConfig.DEFAULT, readOnSight);
        assertThat(ref.swapLog).as("script %s", script).isEmpty();
    }

    /** Plays a script at 30 frames/s; the world refuses what is not physical (overlaps, leaving the table). */
    static Referee run(List<Action> script, AntennaZones zones, double miss, long seed) {
        return run(script, zones, miss, seed, BinderConfig.DEFAULT);
    }

    static Referee run(List<Action> script, AntennaZones zones, double miss, long seed, BinderConfig bc) {
        return run(script, zones, miss, seed, bc, false);
    }

    /**
     * @param readOnSight the station's read on sight: when the binder awaits a read (a track appeared after the last
     *                    read, a binding is held), the reader is read 10 ms after the frame ({@code TagPoller.readSoon})
     */
    static Referee run(List<Action> script, AntennaZones zones, double miss, long seed, BinderConfig bc, boolean readOnSight) {
        int n = 5;
        String[] epc = new String[n];
        for (int i = 0; i < n; i++) epc[i] = Epc.parse("urn:epc:id:gid:95100000.12345." + (i + 1)).toHex();
        boolean[] present = new boolean[n];
        int[] side = new int[n];
        double[] x = new double[n], y = new double[n], vx = new double[n], vy = new double[n], moveUntil = new double[n],
                occludedUntil = new double[n], flipAt = new double[n];
        java.util.Arrays.fill(side, 1);
        List<double[]> departures = new ArrayList<>(); // {t, x, y} of every departure: a box may leave twice within a second
        java.util.Arrays.fill(flipAt, -1);
        TableWorld world = new TableWorld(zones, 0.0005, seed);
        Referee ref = new Referee(TrackerConfig.DEFAULT, bc, zones);
        ref.world = world;
        double t = 0, fps = 30;
        List<Action> all = new ArrayList<>(script);
        all.add(new Wait(3));
        for (Action a : all) {
            if (a instanceof Arrive ar) {
                    if (present[ar.box()] || !free(ar.x(), ar.y(), ar.box(), present, x, y)) continue;
                    // No box shows where another was lifted less than a second before (a hand has to bring it): the place
                    // of the departure counts even when that box is back elsewhere since (a departed box may re-arrive at once;
                    // without this, box 0 lifted and put down 0.2 m away let box 2 show where box 0 had stood, in the same frame).
                    // A box put down hidden there shows only when that second is over.
                    boolean vacated = false;
                    double revealAt = -1;
                    for (double[] d : departures)
                        if (t - d[0] < 1.0 && Math.hypot(ar.x() - d[1], ar.y() - d[2]) < 0.09) {
                            if (t < occludedUntil[ar.box()]) revealAt = Math.max(revealAt, d[0] + 1.0);
                            else vacated = true;
                        }
                    if (vacated) continue;
                    if (revealAt > 0) occludedUntil[ar.box()] = Math.max(occludedUntil[ar.box()], revealAt);
                    present[ar.box()] = true;
                    x[ar.box()] = ar.x();
                    y[ar.box()] = ar.y();
                    vx[ar.box()] = vy[ar.box()] = 0;
                } else if (a instanceof Move mv) {
                    vx[mv.box()] = mv.speed() * Math.cos(Math.toRadians(mv.headingDeg()));
                    vy[mv.box()] = mv.speed() * Math.sin(Math.toRadians(mv.headingDeg()));
                    moveUntil[mv.box()] = t + mv.durS();
                } else if (a instanceof Occlude oc) {
                    occludedUntil[oc.box()] = Math.max(occludedUntil[oc.box()], t + oc.durS());
                } else if (a instanceof Flip fl) {
                    occludedUntil[fl.box()] = Math.max(occludedUntil[fl.box()], t + 0.5);
                    flipAt[fl.box()] = t + 0.4;
                } else if (a instanceof Depart dp) {
                    if (present[dp.box()]) {
                        departures.add(new double[] {t, x[dp.box()], y[dp.box()]});
                    }
                    present[dp.box()] = false;
                } else if (a instanceof Wait w) {
                    double end = t + w.durS();
                    while (t < end) {
                        t += 1 / fps;
                        for (int i = 0; i < n; i++) {
                            if (!present[i]) continue;
                            if (flipAt[i] >= 0 && t >= flipAt[i]) {
                                side[i] = side[i] == 1 ? 2 : 1;
                                flipAt[i] = -1;
                            }
                            if (t >= moveUntil[i]) continue;
                            double k = t < occludedUntil[i] ? Math.min(1, 0.05 / Math.max(1e-9, Math.hypot(vx[i], vy[i]))) : 1;
                            double nx = x[i] + k * vx[i] / fps, ny = y[i] + k * vy[i] / fps;
                            if (nx < -0.12 || nx > 0.22 || ny < -0.11 || ny > 0.11 || !free(nx, ny, i, present, x, y)) moveUntil[i] = 0;
                            else {
                                x[i] = nx;
                                y[i] = ny;
                            }
                        }
                        List<TableWorld.Box> boxes = new ArrayList<>();
                        for (int i = 0; i < n; i++)
                            boxes.add(new TableWorld.Box(i, epc[i], BOX, present[i], side[i], x[i], y[i], 0, t < occludedUntil[i]));
                        BinderFrame bf = ref.play(world.step(t, boxes, miss));
                        if (readOnSight && bf.awaitsRead()) world.readNow(t + 0.01, boxes);
                    }
                }
        }
        return ref;
    }

    private static boolean free(double px, double py, int self, boolean[] present, double[] x, double[] y) {
        for (int j = 0; j < present.length; j++)
            if (j != self && present[j] && Math.hypot(px - x[j], py - y[j]) < 0.09) return false;
        return true;
    }
}

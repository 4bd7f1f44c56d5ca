package org.autoid.pose.core.sim;

import org.autoid.pose.core.geometry.BoxDimensions;
import org.autoid.pose.core.geometry.Side;

import java.util.ArrayList;
import java.util.List;
import java.util.SplittableRandom;

/**
 * Several boxes on the table over time, with the ground truth per frame per box (issue 13, point
 * 6): boxes arrive one by one at set intervals (some together if asked), move on paths that cross
 * (one figure-eight for all, at different times along it, so they pass the crossing at different
 * moments and never collide), a hand passes over their markers for a second at a time, then they
 * leave one by one; the cycle repeats. Pure and deterministic for its seed.
 */
public final class TableScript implements TableScene {
    /** Where box {@code index} is at a time: side up, centre over (x, y), marker axis at yaw; or not on the table. */
    public record BoxState(int index, boolean present, Side side, double x, double y, double yawDeg, boolean occluded) {}

    /** A hand over the table: a flat rectangle at {@code heightM}, centre (x, y), long side along yaw. */
    public record Hand(double x, double y, double yawDeg, double lengthM, double widthM, double heightM) {}

    /** One box of the script: its EPC, box class and when it is on the table in each cycle. */
    public record Actor(String epcHex, BoxDimensions box, double arriveS, double leaveS, double homeX, double homeY,
                        double yaw0, Side side) {}

    /** An interval in a cycle during which a hand hovers over one box's marker. */
    public record HandPass(int box, double fromS, double toS) {}

    /** The second product of the embedded ONS table (box-small.pml): 0.08 × 0.04 × 0.05 m, 4 mm module. */
    public static final BoxDimensions SMALL_BOX = new BoxDimensions(0.08, 0.04, 0.05, 0.004);

    private final List<Actor> actors;
    private final List<HandPass> hands;
    private final double cycleS, moveFromS, moveToS, periodS, ax, ay, cx, cy;
    private final double[] phase;
    private final double cameraHeightM;

    private TableScript(List<Actor> actors, List<HandPass> hands, double cycleS, double moveFromS, double moveToS,
                        double periodS, double cx, double cy, double ax, double ay, double[] phase, double cameraHeightM) {
        this.actors = List.copyOf(actors);
        this.hands = List.copyOf(hands);
        this.cycleS = cycleS;
        this.moveFromS = moveFromS;
        this.moveToS = moveToS;
        this.periodS = periodS;
        this.cx = cx;
        this.cy = cy;
        this.ax = ax;
        this.ay = ay;
        this.phase = phase.clone();
        this.cameraHeightM = cameraHeightM;
    }

    /** Settings of {@link #demo}. */
    public record Options(int boxes, boolean sameClass, double arrivalGapS, boolean someTogether, double moveS,
                          double handEveryS, long seed) {
        public Options {
            if (boxes < 1 || boxes > 16) throw new IllegalArgumentException("--boxes must be 1..16, was " + boxes);
            if (!(arrivalGapS > 0)) throw new IllegalArgumentException("arrival gap must be > 0 s");
        }

        public static Options of(int boxes, boolean sameClass) {
            return new Options(boxes, sameClass, 1.5, false, 24, 4, 1);
        }
    }

    /**
     * The demo script for the paper's rig: {@code boxes} boxes, all the sample box (0.10 × 0.05 × 0.05 m,
     * 5 mm module, EPC class 12345) or, when not {@code sameClass}, every other one {@link #SMALL_BOX}
     * (class 12346); EPCs {@code urn:epc:id:gid:95100000.CLASS.(i+1)}, in view of the rig's camera.
     */
    public static TableScript demo(Options o, double cameraHeightM) {
        int n = o.boxes();
        // Home slots: a grid over the rig's view (about x -0.12..0.22, y -0.11..0.11 m), 0.12 m apart.
        double[][] slots = {{-0.07, -0.06}, {0.05, -0.06}, {0.17, -0.06}, {-0.07, 0.06}, {0.05, 0.06}, {0.17, 0.06},
                {-0.07, 0.0}, {0.17, 0.0}, {0.05, 0.0}, {-0.01, -0.09}, {0.11, -0.09}, {-0.01, 0.09}, {0.11, 0.09},
                {-0.11, 0.09}, {0.21, 0.09}, {-0.11, -0.09}};
        List<Actor> actors = new ArrayList<>();
        double t = 0.6;
        for (int i = 0; i < n; i++) {
            if (!(o.someTogether() && i % 3 == 2)) t = 0.6 + i * o.arrivalGapS(); // every third arrives with the one before
            else t = actors.get(i - 1).arriveS();
            // Not the same class: every other box is the embedded ONS table's second product (box-small.pml).
            boolean small = !o.sameClass() && i % 2 == 1;
            BoxDimensions box = small ? SMALL_BOX : SceneSuites.paperBox();
            String epc = org.autoid.pose.core.autoid.Epc.parse("urn:epc:id:gid:95100000." + (small ? 12346 : 12345) + "." + (i + 1)).toHex();
            actors.add(new Actor(epc, box, t, 0, slots[i][0], slots[i][1], 20 + 37 * i, Side.TOP));
        }
        double arrived = actors.stream().mapToDouble(Actor::arriveS).max().orElse(0) + 1.0;
        double moveFrom = arrived, moveTo = arrived + o.moveS();
        List<Actor> withLeave = new ArrayList<>();
        for (int i = 0; i < n; i++) {
            Actor a = actors.get(i);
            withLeave.add(new Actor(a.epcHex(), a.box(), a.arriveS(), moveTo + 1.0 + i * o.arrivalGapS(), a.homeX(), a.homeY(), a.yaw0(), a.side()));
        }
        double cycle = moveTo + 1.0 + n * o.arrivalGapS() + 2.0;
        // The figure-eight x = cx + ax sin θ, y = cy + ay sin 2θ: all boxes on it at different phases, chosen to keep the
        // centres as far apart as the curve allows (at least 0.085 m, else the boxes stay at their slots).
        SplittableRandom rng = new SplittableRandom(o.seed());
        double cxx = 0.05, cyy = 0, axx = 0.15, ayy = 0.09, period = 12;
        double[] ph = new double[n];
        double best = -1;
        for (int tries = 0; tries < 3000; tries++) {
            double[] cand = new double[n];
            for (int i = 0; i < n; i++) cand[i] = rng.nextDouble(0, 2 * Math.PI);
            double d = n == 1 ? 1 : minDistance(cand, axx, ayy);
            if (d > best) { best = d; ph = cand; }
        }
        boolean moving = best >= 0.085;
        List<HandPass> hands = new ArrayList<>();
        if (o.handEveryS() > 0)
            for (double h = moveFrom + 1.5, k = 0; h + 1 < moveTo; h += o.handEveryS(), k++) hands.add(new HandPass((int) (k % n), h, h + 1.0));
        return new TableScript(withLeave, hands, cycle, moveFrom, moveTo, period, cxx, cyy, moving ? axx : 0, moving ? ayy : 0, ph,
                cameraHeightM);
    }

    private static double minDistance(double[] ph, double ax, double ay) {
        double min = Double.MAX_VALUE;
        for (int s = 0; s < 360; s++) {
            double th = 2 * Math.PI * s / 360;
            for (int i = 0; i < ph.length; i++)
                for (int j = i + 1; j < ph.length; j++) {
                    double xi = ax * Math.sin(th + ph[i]), yi = ay * Math.sin(2 * (th + ph[i]));
                    double xj = ax * Math.sin(th + ph[j]), yj = ay * Math.sin(2 * (th + ph[j]));
                    min = Math.min(min, Math.hypot(xi - xj, yi - yj));
                }
        }
        return min;
    }

    public List<Actor> actors() {
        return actors;
    }

    public double cycleS() {
        return cycleS;
    }

    /** True when the boxes move (a crossing dance was found); false: they stay at their home slots. */
    public boolean moving() {
        return ax > 0;
    }

    /** Every box's state at {@code t} seconds (any t ≥ 0; the script repeats every {@link #cycleS()}). */
    public List<BoxState> at(double t) {
        double u = t % cycleS;
        List<BoxState> out = new ArrayList<>(actors.size());
        for (int i = 0; i < actors.size(); i++) out.add(state(i, u));
        return out;
    }

    private BoxState state(int i, double u) {
        Actor a = actors.get(i);
        boolean present = u >= a.arriveS() && u < a.leaveS();
        double x = a.homeX(), y = a.homeY(), yaw = a.yaw0();
        if (u > moveFromS && u < moveToS + 1.0 && ax > 0) {
            // Ease from the home slot onto the figure-eight and back (1 s each way), turning 25°/s on it.
            double tm = Math.min(u, moveToS) - moveFromS;
            double th = 2 * Math.PI * tm / periodS + phase[i];
            double fx = cx + ax * Math.sin(th), fy = cy + ay * Math.sin(2 * th);
            double w = Math.min(1, Math.min(u - moveFromS, Math.max(0, moveToS + 1.0 - u)));
            w = w * w * (3 - 2 * w);
            x = (1 - w) * x + w * fx;
            y = (1 - w) * y + w * fy;
            yaw = a.yaw0() + 25 * tm;
        }
        boolean occ = false;
        for (HandPass h : hands) if (h.box() == i && u >= h.fromS() && u < h.toS()) occ = true;
        return new BoxState(i, present, a.side(), x, y, yaw % 360, present && occ);
    }

    /**
     * The hands over the table at {@code t}: each hovers at 0.2 m on the line from the camera's centre
     * (0, 0, camera height) to its box's marker, so it hides that marker from the camera.
     */
    public List<Hand> handsAt(double t) {
        double u = t % cycleS;
        List<Hand> out = new ArrayList<>();
        for (HandPass h : hands) {
            if (u < h.fromS() || u >= h.toS()) continue;
            BoxState b = state(h.box(), u);
            if (!b.present()) continue;
            double top = actors.get(h.box()).box().height(), hh = 0.2;
            double s = (cameraHeightM - hh) / (cameraHeightM - top);
            out.add(new Hand(b.x() * s, b.y() * s, b.yawDeg(), 0.08, 0.06, hh));
        }
        return out;
    }
}

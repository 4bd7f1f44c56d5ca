package org.autoid.pose.station;

import org.autoid.pose.core.autoid.Epc;
import org.autoid.pose.core.geometry.BoxDimensions;
import org.autoid.pose.core.geometry.Pose;
import org.autoid.pose.core.geometry.Side;
import org.autoid.pose.core.sim.SceneSuites;
import org.autoid.pose.core.sim.TableScene;
import org.autoid.pose.core.sim.TableScript;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.function.LongSupplier;

/**
 * A simulated table whose boxes the operator places by hand (issue 13, point 7: the window adds,
 * removes, drags and turns single boxes and chooses each one's product). Each box has its own EPC
 * ({@code urn:epc:id:gid:95100000.CLASS.SERIAL}, a new serial per box) of one of the embedded ONS
 * table's two products, so the station finds its PML as for any tag.
 *
 * <p>A dragged box <em>slides</em> toward where it was put at up to {@link #SLIDE_MPS} (a hand
 * carries a box; a box does not jump), so the station's tracker can follow it frame to frame and the
 * box keeps its binding; the cursor may run ahead. Turning and turning over are at once.
 * Choosing another product for a box puts a box of that product in its place: another EPC (the
 * old tag departs, the new one arrives and is bound by the rules).
 *
 * <p>Thread-safe: the window changes it on the FX thread while the camera renders it on the capture
 * thread; every change makes a new immutable list, and {@link #actors()} only grows (a removed box
 * stays, not present), as {@link TableScene} asks.
 */
public final class HandPlacedTable implements TableScene {
    /** How fast a box slides toward where it was dragged: the no-swap tests' fastest box (m/s). */
    public static final double SLIDE_MPS = 0.15;

    /** The products of the embedded ONS table (docs/autoid.md): the PML a box's EPC class leads to. */
    public enum Product {
        SAMPLE("box.pml (0.10 × 0.05 × 0.05 m)", "12345 sample box", 12345, SceneSuites.paperBox()),
        SMALL("box-small.pml (0.08 × 0.04 × 0.05 m)", "12346 small box", 12346, TableScript.SMALL_BOX);

        public final String label, shortLabel;
        public final int classRef;
        public final BoxDimensions box;

        Product(String label, String shortLabel, int classRef, BoxDimensions box) {
            this.label = label;
            this.shortLabel = shortLabel;
            this.classRef = classRef;
            this.box = box;
        }

        public static Product of(BoxDimensions b) {
            for (Product p : values()) if (p.box.equals(b)) return p;
            return null;
        }
    }

    /** One box as placed: where it slides from and to (since {@code t0}, nanos), its side and yaw, whether still on the table. */
    private record Piece(TableScript.Actor actor, boolean present, Side side, double fromX, double fromY, double toX, double toY,
                         double yawDeg, long t0) {
        double[] at(long now) {
            double d = Math.hypot(toX - fromX, toY - fromY);
            if (d < 1e-9) return new double[] {toX, toY};
            double f = Math.min(1, SLIDE_MPS * Math.max(0, now - t0) / 1e9 / d);
            return new double[] {fromX + f * (toX - fromX), fromY + f * (toY - fromY)};
        }
    }

    /** Where new boxes go (over the rig's view, at least 85 mm apart): the first one clear of every box. */
    private static final double[][] SLOTS = {{-0.07, -0.06}, {0.05, -0.06}, {0.17, -0.06}, {-0.07, 0.06}, {0.05, 0.06}, {0.17, 0.06},
            {-0.01, 0.0}, {0.11, 0.0}};
    /** A slot is clear when no box is (or slides to) nearer than this: boxes of 0.10 × 0.05 m do not overlap. */
    private static final double CLEAR_M = 0.08;

    private final LongSupplier clock;
    private volatile List<Piece> pieces = List.of();
    private int nextSerial = 1;

    /** @param clock nanoseconds (System::nanoTime; tests may drive their own) */
    public HandPlacedTable(LongSupplier clock) {
        this.clock = clock;
    }

    public HandPlacedTable() {
        this(System::nanoTime);
    }

    /** {@code n} boxes at the first free slots, all the sample box or, when not {@code sameClass}, every other one the small box. */
    public static HandPlacedTable of(int n, boolean sameClass) {
        if (n < 0 || n > SLOTS.length) throw new IllegalArgumentException("boxes must be 0.." + SLOTS.length + ", was " + n);
        HandPlacedTable t = new HandPlacedTable();
        for (int i = 0; i < n; i++) t.add(!sameClass && i % 2 == 1 ? Product.SMALL : Product.SAMPLE);
        return t;
    }

    /** One box on the table now (for the window): its index (the station's truth names it so), EPC, product and pose. */
    public record Placed(int index, String epcHex, Product product, Side side, double x, double y, double yawDeg) {
        public Pose pose() {
            return Pose.resting(product.box, side, x, y, yawDeg);
        }
    }

    /** The boxes on the table now, where they are (sliding ones part way). */
    public List<Placed> boxes() {
        long now = clock.getAsLong();
        List<Placed> out = new ArrayList<>();
        List<Piece> ps = pieces;
        for (int i = 0; i < ps.size(); i++) {
            Piece p = ps.get(i);
            if (!p.present) continue;
            double[] xy = p.at(now);
            out.add(new Placed(i, p.actor.epcHex(), Product.of(p.actor.box()), p.side, xy[0], xy[1], p.yawDeg));
        }
        return out;
    }

    /** Where box {@code index} is sliding to (the cursor's place), or null when it is not on the table. */
    public double[] target(int index) {
        List<Piece> ps = pieces;
        if (index < 0 || index >= ps.size() || !ps.get(index).present) return null;
        return new double[] {ps.get(index).toX, ps.get(index).toY};
    }

    /**
     * Adds a box of {@code product} at the first slot clear of every box (side 1 up); returns its index.
     *
     * @throws IllegalStateException when every slot is taken
     */
    public synchronized int add(Product product) {
        long now = clock.getAsLong();
        double[] at = null;
        outer:
        for (double[] s : SLOTS) {
            for (Piece p : pieces) {
                if (!p.present) continue;
                double[] xy = p.at(now);
                if (Math.hypot(xy[0] - s[0], xy[1] - s[1]) < CLEAR_M || Math.hypot(p.toX - s[0], p.toY - s[1]) < CLEAR_M) continue outer;
            }
            at = s;
            break;
        }
        if (at == null) throw new IllegalStateException("no free place on the table for another box (" + SLOTS.length + " places): move or remove one first");
        return addAt(product, at[0], at[1], 20 + 37 * pieces.size(), Side.TOP);
    }

    private synchronized int addAt(Product product, double x, double y, double yawDeg, Side side) {
        String epc = Epc.parse(String.format(Locale.ROOT, "urn:epc:id:gid:95100000.%d.%d", product.classRef, nextSerial++)).toHex();
        TableScript.Actor a = new TableScript.Actor(epc, product.box, 0, Double.POSITIVE_INFINITY, x, y, yawDeg, side);
        List<Piece> next = new ArrayList<>(pieces);
        next.add(new Piece(a, true, side, x, y, x, y, Pose.normalizeDeg(yawDeg), clock.getAsLong()));
        pieces = List.copyOf(next);
        return next.size() - 1;
    }

    /** Takes box {@code index} off the table (its tag leaves the reader's field). */
    public synchronized void remove(int index) {
        Piece p = piece(index);
        double[] xy = p.at(clock.getAsLong());
        replace(index, new Piece(p.actor, false, p.side, xy[0], xy[1], xy[0], xy[1], p.yawDeg, clock.getAsLong()));
    }

    /** Box {@code index} slides from where it is now toward (x, y), at up to {@link #SLIDE_MPS}. */
    public synchronized void moveTo(int index, double x, double y) {
        Piece p = piece(index);
        long now = clock.getAsLong();
        double[] xy = p.at(now);
        replace(index, new Piece(p.actor, true, p.side, xy[0], xy[1], x, y, p.yawDeg, now));
    }

    /** Turns box {@code index} to {@code yawDeg} (at once). */
    public synchronized void turnTo(int index, double yawDeg) {
        Piece p = piece(index);
        replace(index, new Piece(p.actor, true, p.side, p.fromX, p.fromY, p.toX, p.toY, Pose.normalizeDeg(yawDeg), p.t0));
    }

    /** Turns box {@code index} over: {@code side} up (at once). */
    public synchronized void setSide(int index, Side side) {
        Piece p = piece(index);
        replace(index, new Piece(p.actor, true, side, p.fromX, p.fromY, p.toX, p.toY, p.yawDeg, p.t0));
    }

    /**
     * Puts a box of {@code product} in the place of box {@code index} (same place, side and yaw):
     * another EPC. Returns the new box's index ({@code index} itself when it already is that product).
     */
    public synchronized int setProduct(int index, Product product) {
        Piece p = piece(index);
        if (p.actor.box().equals(product.box)) return index;
        double[] xy = p.at(clock.getAsLong());
        remove(index);
        return addAt(product, xy[0], xy[1], p.yawDeg, p.side);
    }

    private Piece piece(int index) {
        List<Piece> ps = pieces;
        if (index < 0 || index >= ps.size() || !ps.get(index).present) throw new IllegalArgumentException("no box " + index + " on the table");
        return ps.get(index);
    }

    private void replace(int index, Piece p) {
        List<Piece> next = new ArrayList<>(pieces);
        next.set(index, p);
        pieces = List.copyOf(next);
    }

    @Override
    public List<TableScript.Actor> actors() {
        List<TableScript.Actor> out = new ArrayList<>();
        for (Piece p : pieces) out.add(p.actor);
        return out;
    }

    /** The boxes now ({@code t} is the camera's clock; a hand-placed table lives on its own clock). */
    @Override
    public List<TableScript.BoxState> at(double t) {
        long now = clock.getAsLong();
        List<Piece> ps = pieces;
        List<TableScript.BoxState> out = new ArrayList<>(ps.size());
        for (int i = 0; i < ps.size(); i++) {
            Piece p = ps.get(i);
            double[] xy = p.at(now);
            out.add(new TableScript.BoxState(i, p.present, p.side, xy[0], xy[1], p.yawDeg, false));
        }
        return out;
    }

    @Override
    public List<TableScript.Hand> handsAt(double t) {
        return List.of();
    }
}

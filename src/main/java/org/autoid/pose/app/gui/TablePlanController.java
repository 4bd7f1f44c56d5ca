package org.autoid.pose.app.gui;

import javafx.fxml.FXML;
import javafx.geometry.Point2D;
import javafx.scene.canvas.Canvas;
import javafx.scene.canvas.GraphicsContext;
import javafx.scene.control.ChoiceBox;
import javafx.scene.control.Label;
import javafx.scene.input.MouseEvent;
import javafx.scene.input.ScrollEvent;
import javafx.scene.layout.Pane;
import javafx.scene.paint.Color;
import javafx.scene.text.Font;
import org.autoid.pose.app.gui.feed.SimulatedFeed;
import org.autoid.pose.app.gui.feed.SimulatedFeed.BoxPlacement;
import org.autoid.pose.core.geometry.BoxDimensions;
import org.autoid.pose.core.geometry.CameraParams;
import org.autoid.pose.core.geometry.ExactCamera;
import org.autoid.pose.core.geometry.Pose;
import org.autoid.pose.core.geometry.Side;
import org.autoid.pose.core.geometry.Vec3;
import org.autoid.pose.core.pose.FramePose;
import org.autoid.pose.core.pose.FrameStatus;

import org.autoid.pose.app.gui.model.FrameResult;
import org.autoid.pose.app.gui.model.TrackRow;
import org.autoid.pose.core.track.Zone;
import org.autoid.pose.station.HandPlacedTable;
import org.autoid.pose.station.TagResult;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.Locale;

/**
 * Top-down plan of the table (x right, y up, metres): the camera's view on the table, the
 * (simulated) antenna field, the box as the simulator places it (dashed) and as the camera found it
 * (filled). With the simulator as source, dragging moves the box and the wheel turns it.
 */
public final class TablePlanController {
    @FXML private Pane planPane;
    @FXML private Canvas plan;
    @FXML private ChoiceBox<Side> sideChoice;
    @FXML private Label planHint;
    // issue 13: the boxes of a table placed by hand
    @FXML private javafx.scene.layout.FlowPane boxesRow;
    @FXML private javafx.scene.control.Button addBoxButton, removeBoxButton;
    @FXML private ChoiceBox<HandPlacedTable.Product> productChoice;
    @FXML private Label selectedLabel;
    /** The selected box of the table placed by hand (its index there), -1 for none. */
    private final javafx.beans.property.IntegerProperty selected = new javafx.beans.property.SimpleIntegerProperty(this, "selected", -1);
    private int dragBox = -1;
    private double[] dragBoxFrom;
    private GuiContext ctx;
    private boolean dark;
    // plan transform: screen = (ox + s·x, oy − s·y)
    private double s = 1, ox, oy;
    private Point2D dragStart;
    private BoxPlacement dragFrom;

    void init(GuiContext ctx) {
        this.ctx = ctx;
        plan.widthProperty().bind(planPane.widthProperty());
        plan.heightProperty().bind(planPane.heightProperty());
        plan.widthProperty().addListener(o -> redraw());
        plan.heightProperty().addListener(o -> redraw());
        sideChoice.getItems().setAll(Side.values());
        sideChoice.setValue(ctx.placementProperty().get().sideUp());
        sideChoice.setConverter(new javafx.util.StringConverter<>() {
            @Override public String toString(Side v) { return v == null ? "" : v.number + " " + v.name().toLowerCase(Locale.ROOT); }
            @Override public Side fromString(String t) { return null; }
        });
        sideChoice.setOnAction(e -> {
            HandPlacedTable placed = ctx.placedTableProperty().get();
            if (placed != null) { // the selected box of the table placed by hand is turned over
                HandPlacedTable.Placed b = placedBox(placed, selected.get());
                if (b != null && sideChoice.getValue() != null && sideChoice.getValue() != b.side()) placed.setSide(b.index(), sideChoice.getValue());
                return;
            }
            BoxPlacement p = ctx.placementProperty().get();
            if (sideChoice.getValue() != null && sideChoice.getValue() != p.sideUp())
                ctx.moveBox(new BoxPlacement(sideChoice.getValue(), p.x(), p.y(), p.yawDeg()));
        });
        var placedSource = ctx.placedTableProperty().isNotNull();
        sideChoice.disableProperty().bind(ctx.simulatedProperty().not().or(ctx.tableSourceProperty().and(placedSource.not()))
                .or(placedSource.and(selected.lessThan(0))));
        initPlacedBoxes(placedSource);
        planHint.textProperty().bind(javafx.beans.binding.Bindings.when(placedSource)
                .then("click a box to select it, drag to move it (it slides after the cursor), scroll to turn it")
                .otherwise(javafx.beans.binding.Bindings.when(ctx.tableSourceProperty())
                .then("the boxes follow the table script (dashed: truth, filled: found)")
                .otherwise(javafx.beans.binding.Bindings.when(ctx.simulatedProperty())
                .then("drag the box to move it, scroll to turn it").otherwise("the box moves with the camera's pose"))));
        ctx.model().framePoseProperty().addListener(o -> redraw());
        ctx.model().frameResultProperty().addListener(o -> { if (tableMode()) redraw(); }); // issue 13: several boxes
        ctx.tableZonesProperty().addListener(o -> redraw());
        ctx.placementProperty().addListener(o -> redraw());
        ctx.cameraProperty().addListener(o -> redraw());
        ctx.simulatedProperty().addListener(o -> redraw());
        plan.addEventHandler(MouseEvent.MOUSE_PRESSED, this::pressed);
        plan.addEventHandler(MouseEvent.MOUSE_DRAGGED, this::dragged);
        plan.addEventHandler(MouseEvent.MOUSE_RELEASED, e -> { dragStart = null; dragBox = -1; });
        plan.addEventHandler(ScrollEvent.SCROLL, this::scrolled);
        redraw();
    }

    void setDark(boolean d) { dark = d; redraw(); }

    public Canvas canvas() { return plan; }

    /** Table point (metres) → canvas point. */
    public Point2D toCanvas(double x, double y) { return new Point2D(ox + s * x, oy - s * y); }

    /** Canvas point → table point (metres). */
    public Point2D toTable(double cx, double cy) { return new Point2D((cx - ox) / s, (oy - cy) / s); }

    private void pressed(MouseEvent e) {
        HandPlacedTable placed = ctx.placedTableProperty().get();
        if (placed != null) { // a box of the table placed by hand: select it, drag it from where it is headed
            dragStart = null;
            HandPlacedTable.Placed b = boxAt(placed, toTable(e.getX(), e.getY()));
            select(b == null ? -1 : b.index());
            if (b == null) return;
            dragBox = b.index();
            dragBoxFrom = placed.target(b.index());
            dragStart = toTable(e.getX(), e.getY());
            return;
        }
        if (!ctx.simulatedProperty().get() || ctx.tableSourceProperty().get()) return; // the table script moves its boxes
        dragStart = toTable(e.getX(), e.getY());
        dragFrom = ctx.placementProperty().get();
    }

    private void dragged(MouseEvent e) {
        HandPlacedTable placed = ctx.placedTableProperty().get();
        if (placed != null) {
            if (dragStart == null || dragBox < 0 || dragBoxFrom == null || placed.target(dragBox) == null) return;
            Point2D now = toTable(e.getX(), e.getY());
            placed.moveTo(dragBox, dragBoxFrom[0] + now.getX() - dragStart.getX(), dragBoxFrom[1] + now.getY() - dragStart.getY());
            redraw();
            return;
        }
        if (dragStart == null || !ctx.simulatedProperty().get()) return;
        Point2D now = toTable(e.getX(), e.getY());
        ctx.moveBox(new BoxPlacement(dragFrom.sideUp(), dragFrom.x() + now.getX() - dragStart.getX(),
                dragFrom.y() + now.getY() - dragStart.getY(), dragFrom.yawDeg()));
    }

    private void scrolled(ScrollEvent e) {
        HandPlacedTable placed = ctx.placedTableProperty().get();
        if (placed != null) { // the box under the cursor, else the selected one
            if (e.getDeltaY() == 0) return;
            HandPlacedTable.Placed b = boxAt(placed, toTable(e.getX(), e.getY()));
            if (b == null) b = placedBox(placed, selected.get());
            if (b != null) placed.turnTo(b.index(), b.yawDeg() + Math.signum(e.getDeltaY()) * 5);
            redraw();
            return;
        }
        if (!ctx.simulatedProperty().get() || ctx.tableSourceProperty().get() || e.getDeltaY() == 0) return;
        BoxPlacement p = ctx.placementProperty().get();
        ctx.moveBox(new BoxPlacement(p.sideUp(), p.x(), p.y(), Pose.normalizeDeg(p.yawDeg() + Math.signum(e.getDeltaY()) * 5)));
    }

    /** The camera's field of view on the table plane, as a polygon of table points. */
    static List<double[]> viewOnTable(CameraParams cam) {
        ExactCamera ec = new ExactCamera(cam);
        List<double[]> out = new ArrayList<>();
        int w = cam.width(), h = cam.height(), n = 8;
        for (int i = 0; i < n; i++) add(out, ec, w * i / (double) n, 0);
        for (int i = 0; i < n; i++) add(out, ec, w, h * i / (double) n);
        for (int i = n; i > 0; i--) add(out, ec, w * i / (double) n, h);
        for (int i = n; i > 0; i--) add(out, ec, 0, h * i / (double) n);
        return out;
    }

    private static void add(List<double[]> out, ExactCamera ec, double u, double v) {
        Vec3 p = ec.pixelToPlane(u, v, 0);
        if (p != null) out.add(new double[] {p.x(), p.y()});
    }

    /** The footprint (top face outline, seen from above) of the box at a pose: four table points in order. */
    static List<double[]> footprint(BoxDimensions b, Pose pose) {
        List<Vec3> top = new ArrayList<>();
        for (int i = 0; i < 8; i++) {
            top.add(pose.toWorld(new Vec3(((i & 1) == 0 ? -0.5 : 0.5) * b.length(), ((i & 2) == 0 ? -0.5 : 0.5) * b.width(),
                    ((i & 4) == 0 ? -0.5 : 0.5) * b.height())));
        }
        top.sort(Comparator.comparingDouble(Vec3::z).reversed());
        List<Vec3> four = new ArrayList<>(top.subList(0, 4));
        double cx = pose.centre().x(), cy = pose.centre().y();
        four.sort(Comparator.comparingDouble(p -> Math.atan2(p.y() - cy, p.x() - cx)));
        List<double[]> out = new ArrayList<>();
        for (Vec3 p : four) out.add(new double[] {p.x(), p.y()});
        return out;
    }

    void redraw() {
        if (ctx == null) return;
        double w = plan.getWidth(), h = plan.getHeight();
        GraphicsContext g = plan.getGraphicsContext2D();
        g.setFill(dark ? Color.rgb(38, 39, 43) : Color.rgb(251, 251, 248));
        g.fillRect(0, 0, w, h);
        if (w < 10 || h < 10) return;
        CameraParams cam = ctx.cameraProperty().get();
        List<double[]> view = viewOnTable(cam);
        org.autoid.pose.station.AntennaField af = SimulatedFeed.FIELD;
        double r = af.radius();
        double x0 = Math.min(0, af.x() - r), x1 = Math.max(0, af.x() + r), y0 = Math.min(0, af.y() - r), y1 = Math.max(0, af.y() + r);
        for (double[] p : view) { x0 = Math.min(x0, p[0]); x1 = Math.max(x1, p[0]); y0 = Math.min(y0, p[1]); y1 = Math.max(y1, p[1]); }
        for (Zone z : ctx.tableZonesProperty().get().zones().values()) for (double[] p : zoneOutline(z)) {
            x0 = Math.min(x0, p[0]); x1 = Math.max(x1, p[0]); y0 = Math.min(y0, p[1]); y1 = Math.max(y1, p[1]);
        }
        double m = 0.02;
        x0 -= m; x1 += m; y0 -= m; y1 += m;
        s = Math.min(w / (x1 - x0), h / (y1 - y0));
        ox = (w - s * (x1 + x0)) / 2;
        oy = (h + s * (y1 + y0)) / 2;
        Color fg = dark ? Color.rgb(220, 220, 225) : Color.rgb(40, 40, 45);
        Color grid = dark ? Color.rgb(60, 62, 68) : Color.rgb(225, 225, 220);
        g.setLineWidth(1);
        g.setStroke(grid);
        for (double gx = Math.ceil(x0 * 20) / 20; gx <= x1; gx += 0.05) { Point2D a = toCanvas(gx, y0), b = toCanvas(gx, y1); g.strokeLine(a.getX(), a.getY(), b.getX(), b.getY()); }
        for (double gy = Math.ceil(y0 * 20) / 20; gy <= y1; gy += 0.05) { Point2D a = toCanvas(x0, gy), b = toCanvas(x1, gy); g.strokeLine(a.getX(), a.getY(), b.getX(), b.getY()); }
        // axes at the origin
        g.setStroke(fg);
        Point2D o = toCanvas(0, 0), ax = toCanvas(0.05, 0), ay = toCanvas(0, 0.05);
        g.strokeLine(o.getX(), o.getY(), ax.getX(), ax.getY());
        g.strokeLine(o.getX(), o.getY(), ay.getX(), ay.getY());
        g.setFont(Font.font(10));
        g.setFill(fg);
        g.fillText("x", ax.getX() + 2, ax.getY() + 4);
        g.fillText("y", ay.getX() - 3, ay.getY() - 3);
        // camera view
        g.setStroke(Color.rgb(70, 130, 220));
        g.setLineDashes(6, 4);
        poly(g, view, true);
        g.setLineDashes();
        g.setFill(Color.rgb(70, 130, 220));
        Point2D v0 = toCanvas(view.get(0)[0], view.get(0)[1]);
        g.fillText("camera view", v0.getX() + 3, v0.getY() + 12);
        if (tableMode()) { drawTable(g, fg); return; }
        // antenna field
        g.setStroke(Color.rgb(230, 150, 30));
        g.setFill(Color.rgb(230, 150, 30, 0.10));
        Point2D fc = toCanvas(af.x(), af.y());
        g.fillOval(fc.getX() - s * r, fc.getY() - s * r, 2 * s * r, 2 * s * r);
        g.strokeOval(fc.getX() - s * r, fc.getY() - s * r, 2 * s * r, 2 * s * r);
        g.setFill(Color.rgb(200, 120, 20));
        g.fillText("antenna field (simulated)", fc.getX() - s * r * 0.7, fc.getY() + s * r - 4);
        BoxDimensions box = ctx.objectInfo().dimensions();
        // the simulator's box
        if (ctx.simulatedProperty().get()) {
            BoxPlacement p = ctx.placementProperty().get();
            g.setStroke(fg);
            g.setLineDashes(4, 3);
            g.setLineWidth(1.5);
            poly(g, footprint(box, Pose.resting(box, p.sideUp(), p.x(), p.y(), p.yawDeg())), true);
            g.setLineDashes();
        }
        // the pose the camera found
        FramePose fp = ctx.model().getFramePose();
        if (fp != null && fp.status() == FrameStatus.OK) {
            Pose pose = fp.estimate().pose();
            List<double[]> fpnt = footprint(box, pose);
            g.setFill(Color.rgb(255, 0, 255, 0.35));
            polyFill(g, fpnt);
            g.setStroke(Color.rgb(200, 0, 200));
            g.setLineWidth(2);
            poly(g, fpnt, true);
            Vec3 c = pose.centre();
            double yaw = Math.toRadians(pose.yawDeg());
            Point2D a = toCanvas(c.x(), c.y()), b = toCanvas(c.x() + 0.04 * Math.cos(yaw), c.y() + 0.04 * Math.sin(yaw));
            g.setStroke(Color.rgb(0, 170, 230));
            g.strokeLine(a.getX(), a.getY(), b.getX(), b.getY());
            g.setFill(fg);
            g.setFont(Font.font(12));
            g.fillText(Integer.toString(pose.sideUp().number), a.getX() - 3, a.getY() + 4);
        }
    }

    // ---- issue 13: the simulated table of several boxes, the antenna zones ----

    private int boxesDrawn, posesDrawn;

    public ChoiceBox<Side> sideChoice() { return sideChoice; }

    /** Zones the last redraw drew, for tests. */
    public int zonesDrawn() { return zonesDrawn; }

    private int zonesDrawn;

    /** Boxes whose truth the last redraw drew (table mode), for tests. */
    public int boxesDrawn() { return boxesDrawn; }

    /** Tags whose found pose the last redraw drew (table mode), for tests. */
    public int posesDrawn() { return posesDrawn; }

    /** Whether the source is the simulated table (its frames carry the truth per box) or has antenna zones. */
    private boolean tableMode() {
        FrameResult fr = ctx.model().getFrameResult();
        return ctx.placedTableProperty().get() != null || !ctx.tableZonesProperty().get().isEmpty() || (fr != null && !fr.boxes().isEmpty());
    }

    /**
     * Every antenna zone (outlined, numbered), every box's truth footprint (dashed, from the simulated
     * table) and every tag's found pose (filled, labelled with its short EPC and track). A box's size
     * comes from its tag's PML once looked up, else the paper's box.
     */
    private void drawTable(GraphicsContext g, Color fg) {
        FrameResult fr = ctx.model().getFrameResult();
        Color zoneColour = Color.rgb(230, 150, 30);
        g.setFont(Font.font(10));
        for (var e : ctx.tableZonesProperty().get().zones().entrySet()) {
            List<double[]> pts = zoneOutline(e.getValue());
            g.setFill(Color.rgb(230, 150, 30, 0.08));
            polyFill(g, pts);
            g.setStroke(zoneColour);
            g.setLineWidth(1.2);
            poly(g, pts, true);
            double[] c = e.getValue().centre();
            Point2D p = toCanvas(c[0], c[1]);
            g.setFill(Color.rgb(200, 120, 20));
            g.fillText("antenna " + e.getKey(), p.getX() - 22, p.getY());
        }
        zonesDrawn = ctx.tableZonesProperty().get().zones().size();
        int boxes = 0, poses = 0;
        HandPlacedTable placed = ctx.placedTableProperty().get();
        if (placed != null) boxes = drawPlaced(g, fg, placed);
        if (fr == null) { boxesDrawn = boxes; posesDrawn = 0; return; }
        java.util.Map<String, BoxDimensions> dims = new java.util.HashMap<>();
        for (TagResult t : fr.tags()) t.info().ifPresent(i -> dims.put(t.epcHex(), i.dimensions()));
        BoxDimensions fallback = ctx.objectInfo().dimensions();
        g.setStroke(fg);
        g.setLineDashes(4, 3);
        g.setLineWidth(1.5);
        for (var b : fr.boxes()) {
            if (placed != null || !b.present() || b.truth() == null) continue;
            poly(g, footprint(dims.getOrDefault(b.epcHex(), fallback), b.truth().pose()), true);
            boxes++;
        }
        g.setLineDashes();
        for (TagResult t : fr.tags()) {
            if (t.status() != TagResult.Status.OK || t.pose() == null || t.pose().estimate() == null) continue;
            Pose pose = t.pose().estimate().pose();
            List<double[]> fpnt = footprint(dims.getOrDefault(t.epcHex(), fallback), pose);
            g.setFill(Color.rgb(255, 0, 255, 0.35));
            polyFill(g, fpnt);
            g.setStroke(Color.rgb(200, 0, 200));
            g.setLineWidth(2);
            poly(g, fpnt, true);
            Point2D a = toCanvas(pose.centre().x(), pose.centre().y());
            g.setFill(fg);
            g.setFont(Font.font(11));
            g.fillText(TrackRow.of(t).overlayText(), a.getX() - 24, a.getY() + 4);
            poses++;
        }
        boxesDrawn = boxes;
        posesDrawn = poses;
    }

    // ---- issue 13, point 7: boxes placed by hand (add, remove, product, drag, turn) ----

    private boolean syncingProduct;

    private void initPlacedBoxes(javafx.beans.binding.BooleanBinding placedSource) {
        boxesRow.visibleProperty().bind(placedSource);
        boxesRow.managedProperty().bind(placedSource);
        productChoice.getItems().setAll(HandPlacedTable.Product.values());
        productChoice.setValue(HandPlacedTable.Product.SAMPLE);
        productChoice.setConverter(new javafx.util.StringConverter<>() {
            @Override public String toString(HandPlacedTable.Product p) { return p == null ? "" : p.shortLabel; }
            @Override public HandPlacedTable.Product fromString(String t) { return null; }
        });
        // choosing a product for the selected box puts a box of that product in its place (another EPC); with none selected it is the next box's
        productChoice.setOnAction(e -> {
            HandPlacedTable placed = ctx.placedTableProperty().get();
            HandPlacedTable.Placed b = placed == null ? null : placedBox(placed, selected.get());
            if (syncingProduct || b == null || productChoice.getValue() == null || productChoice.getValue() == b.product()) return;
            select(placed.setProduct(b.index(), productChoice.getValue()));
        });
        removeBoxButton.disableProperty().bind(selected.lessThan(0));
        selected.addListener(o -> showSelection());
        ctx.placedTableProperty().addListener(o -> { select(-1); redraw(); });
        showSelection();
    }

    public javafx.scene.control.Button addBoxButton() { return addBoxButton; }
    public javafx.scene.control.Button removeBoxButton() { return removeBoxButton; }
    public ChoiceBox<HandPlacedTable.Product> productChoice() { return productChoice; }
    /** The selected box's index on the table placed by hand, -1 for none. */
    public javafx.beans.property.ReadOnlyIntegerProperty selectedBoxProperty() { return selected; }

    /** Selects box {@code index} of the table placed by hand (-1: none). */
    public void select(int index) {
        HandPlacedTable placed = ctx.placedTableProperty().get();
        selected.set(placed != null && placedBox(placed, index) != null ? index : -1);
        showSelection();
        redraw();
    }

    private void showSelection() {
        HandPlacedTable placed = ctx.placedTableProperty().get();
        HandPlacedTable.Placed b = placed == null ? null : placedBox(placed, selected.get());
        selectedLabel.setText(b == null ? "no box selected" : "box " + shortEpc(b.epcHex()));
        if (b != null) {
            syncingProduct = true;
            try {
                productChoice.setValue(b.product());
                sideChoice.setValue(b.side());
            } finally {
                syncingProduct = false;
            }
        }
    }

    @FXML private void onAddBox() {
        HandPlacedTable placed = ctx.placedTableProperty().get();
        if (placed == null) return;
        HandPlacedTable.Product p = productChoice.getValue() == null ? HandPlacedTable.Product.SAMPLE : productChoice.getValue();
        try {
            select(placed.add(p));
            ctx.model().error(null);
        } catch (IllegalStateException e) {
            ctx.model().error("table placed by hand: " + e.getMessage());
        }
    }

    @FXML private void onRemoveBox() {
        HandPlacedTable placed = ctx.placedTableProperty().get();
        if (placed == null || placedBox(placed, selected.get()) == null) return;
        placed.remove(selected.get());
        select(-1);
    }

    private static HandPlacedTable.Placed placedBox(HandPlacedTable t, int index) {
        for (HandPlacedTable.Placed b : t.boxes()) if (b.index() == index) return b;
        return null;
    }

    /** The box whose footprint holds the table point (the topmost: the last added), or null. */
    private static HandPlacedTable.Placed boxAt(HandPlacedTable t, Point2D p) {
        HandPlacedTable.Placed hit = null;
        for (HandPlacedTable.Placed b : t.boxes())
            if (inside(footprint(b.product().box, b.pose()), p.getX(), p.getY())) hit = b;
        return hit;
    }

    private static boolean inside(List<double[]> poly, double x, double y) {
        boolean in = false;
        for (int i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
            double[] a = poly.get(i), b = poly.get(j);
            if ((a[1] > y) != (b[1] > y) && x < (b[0] - a[0]) * (y - a[1]) / (b[1] - a[1]) + a[0]) in = !in;
        }
        return in;
    }

    /** "12345.3" for the GID of class 12345, serial 3 (as the overlay writes it). */
    static String shortEpc(String hex) {
        try {
            String uri = org.autoid.pose.core.autoid.Epc.fromHex(hex).toPureUri();
            String[] f = uri.substring(uri.lastIndexOf(':') + 1).split("\\.");
            return f.length >= 2 ? f[f.length - 2] + "." + f[f.length - 1] : uri;
        } catch (RuntimeException e) {
            return hex;
        }
    }

    /** The boxes placed by hand where they are now (dashed; the selected one in blue, with where it slides to). */
    private int drawPlaced(GraphicsContext g, Color fg, HandPlacedTable placed) {
        int n = 0;
        for (HandPlacedTable.Placed b : placed.boxes()) {
            boolean sel = b.index() == selected.get();
            g.setStroke(sel ? Color.rgb(40, 110, 230) : fg);
            g.setLineWidth(sel ? 2.5 : 1.5);
            g.setLineDashes(4, 3);
            poly(g, footprint(b.product().box, b.pose()), true);
            g.setLineDashes();
            double[] to = placed.target(b.index());
            if (sel && to != null && Math.hypot(to[0] - b.x(), to[1] - b.y()) > 0.002) {
                Point2D a = toCanvas(b.x(), b.y()), c = toCanvas(to[0], to[1]);
                g.setStroke(Color.rgb(40, 110, 230));
                g.setLineWidth(1);
                g.strokeLine(a.getX(), a.getY(), c.getX(), c.getY());
                g.strokeOval(c.getX() - 3, c.getY() - 3, 6, 6);
            }
            Point2D c = toCanvas(b.x(), b.y());
            g.setFill(sel ? Color.rgb(40, 110, 230) : fg);
            g.setFont(Font.font(9));
            g.fillText(shortEpc(b.epcHex()), c.getX() - 18, c.getY() - s * b.product().box.width() * 0.5 - 3);
            n++;
        }
        return n;
    }

    /** A zone as table points: a polygon's own, a circle's as 48 points. */
    private static List<double[]> zoneOutline(Zone z) {
        if (z instanceof Zone.Polygon p) return p.points();
        Zone.Circle c = (Zone.Circle) z;
        List<double[]> pts = new ArrayList<>();
        for (int i = 0; i < 48; i++) {
            double a = 2 * Math.PI * i / 48;
            pts.add(new double[] {c.x() + c.radius() * Math.cos(a), c.y() + c.radius() * Math.sin(a)});
        }
        return pts;
    }

    private void poly(GraphicsContext g, List<double[]> pts, boolean closed) {
        int n = pts.size();
        double[] xs = new double[n], ys = new double[n];
        for (int i = 0; i < n; i++) { Point2D p = toCanvas(pts.get(i)[0], pts.get(i)[1]); xs[i] = p.getX(); ys[i] = p.getY(); }
        if (closed) g.strokePolygon(xs, ys, n);
        else g.strokePolyline(xs, ys, n);
    }

    private void polyFill(GraphicsContext g, List<double[]> pts) {
        int n = pts.size();
        double[] xs = new double[n], ys = new double[n];
        for (int i = 0; i < n; i++) { Point2D p = toCanvas(pts.get(i)[0], pts.get(i)[1]); xs[i] = p.getX(); ys[i] = p.getY(); }
        g.fillPolygon(xs, ys, n);
    }
}

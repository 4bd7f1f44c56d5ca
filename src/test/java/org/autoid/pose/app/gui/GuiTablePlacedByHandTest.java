package org.autoid.pose.app.gui;

import javafx.geometry.Point2D;
import javafx.scene.input.MouseButton;
import javafx.stage.Stage;
import org.autoid.pose.app.gui.model.FrameResult;
import org.autoid.pose.core.geometry.Vec3;
import org.autoid.pose.station.HandPlacedTable;
import org.autoid.pose.station.TagResult;
import org.junit.jupiter.api.Test;
import org.testfx.api.FxRobot;
import org.testfx.framework.junit5.Start;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

import static org.assertj.core.api.Assertions.assertThat;

/**
 * Issue 13, point 7: the table view's boxes placed by hand. One box, then a second identical one
 * added (bound by arrival), dragged (it keeps its EPC: its pose follows it), the first one given
 * the other product (its old EPC departs, the new one is bound by module), the dragged one removed
 * (its EPC departs). Every frame of the run is checked: no pose under another box's EPC.
 */
class GuiTablePlacedByHandTest extends GuiTestSupport {
    @Start void start(Stage s) { open(s); }

    /** Every OK pose of every frame must lie on its own box (from the frame's truth per box). */
    private final List<String> swaps = new ArrayList<>();

    private void watchForSwaps() {
        fxRun(() -> window.context().model().frameResultProperty().addListener((o, a, f) -> {
            if (f == null) return;
            for (TagResult t : f.tags()) {
                if (t.status() != TagResult.Status.OK || t.pose() == null || t.pose().estimate() == null) continue;
                Vec3 c = t.pose().estimate().pose().centre();
                String nearest = null;
                double best = 1e9;
                for (var b : f.boxes()) {
                    if (!b.present() || b.truth() == null) continue;
                    double d = Math.hypot(b.truth().pose().centre().x() - c.x(), b.truth().pose().centre().y() - c.y());
                    if (d < best) { best = d; nearest = b.epcHex(); }
                }
                if (nearest != null && best < 0.03 && !nearest.equals(t.epcHex()))
                    swaps.add(String.format(Locale.ROOT, "frame %d: %s posed on box %s", f.seq(), t.epcText(), nearest));
            }
        }));
    }

    private HandPlacedTable table() {
        return fx(() -> window.context().placedTableProperty().get());
    }

    /** The tag's bound OK pose in frame {@code f} within {@code tol} of the box's place now, or null. */
    private static TagResult posedAt(FrameResult f, String epcHex, double x, double y, double tol) {
        for (TagResult t : f.tags())
            if (t.epcHex().equals(epcHex) && t.status() == TagResult.Status.OK && t.boundBy() != null && t.trackId() >= 0
                    && Math.hypot(t.pose().estimate().pose().centre().x() - x, t.pose().estimate().pose().centre().y() - y) < tol) return t;
        return null;
    }

    private FrameResult waitPosed(String what, HandPlacedTable.Placed b) {
        return waitForFrame(what, 90, f -> posedAt(f, b.epcHex(), b.x(), b.y(), 0.003) != null);
    }

    /** An angle difference in (-180, 180] degrees. */
    private static double turn(double d) {
        return d - 360 * Math.ceil((d - 180) / 360);
    }

    private static boolean inField(FrameResult f, String epcHex) {
        return f.tags().stream().anyMatch(t -> t.epcHex().equals(epcHex));
    }

    @Test
    void addDragChangeTheProductAndRemoveSingleBoxes(FxRobot robot) {
        watchForSwaps();
        fxRun(() -> {
            javafx.scene.Node n = window.controller().tracks().table();
            while (n != null && !(n instanceof javafx.scene.control.TitledPane)) n = n.getParent();
            ((javafx.scene.control.TitledPane) n).setExpanded(true);
            window.controller().tracks().boxesSpinner().getValueFactory().setValue(1);
            window.controller().tracks().antennasSpinner().getValueFactory().setValue(1);
            window.controller().tracks().sameClassCheck().setSelected(true);
        });
        click(robot, window.controller().tracks().placeByHandButton());
        waitUntil("the table placed by hand", 60, () -> window.context().placedTableProperty().get() != null);
        HandPlacedTable boxes = table();
        HandPlacedTable.Placed first = fx(() -> boxes.boxes().get(0));
        waitPosed("the first box bound with its pose", first);

        // Add a box of the same product: its tag arrives, its track is born, the arrival binds them.
        TablePlanController plan = window.controller().table();
        fxRun(() -> plan.productChoice().setValue(HandPlacedTable.Product.SAMPLE));
        click(robot, plan.addBoxButton());
        waitUntil("two boxes on the table", 10, () -> boxes.boxes().size() == 2);
        HandPlacedTable.Placed second = fx(() -> boxes.boxes().get(1));
        assertThat(fx(() -> plan.selectedBoxProperty().get())).isEqualTo(second.index());
        FrameResult f = waitPosed("the added box bound with its pose", second);
        TagResult added = posedAt(f, second.epcHex(), second.x(), second.y(), 0.003);
        assertThat(added.boundBy()).isIn("arrival", "module");
        assertThat(posedAt(waitPosed("both boxes posed", first), first.epcHex(), first.x(), first.y(), 0.003)).isNotNull();

        // Drag the added box 40 mm along y: it slides there, tracked, and keeps its EPC.
        // (the click on Add box scrolled the side panel to its top: the table view is the panel's first part, in view)
        Point2D from = fx(() -> plan.canvas().localToScreen(plan.toCanvas(second.x(), second.y())));
        Point2D to = fx(() -> plan.canvas().localToScreen(plan.toCanvas(second.x(), second.y() + 0.04)));
        robot.drag(from, MouseButton.PRIMARY).moveTo(to).drop();
        double[] target = fx(() -> boxes.target(second.index()));
        assertThat(target[1] - second.y()).isBetween(0.03, 0.05);
        waitUntil("the dragged box at its new place", 20, () -> {
            HandPlacedTable.Placed b = boxes.boxes().get(1);
            return Math.hypot(b.x() - target[0], b.y() - target[1]) < 1e-6;
        });
        HandPlacedTable.Placed dragged = fx(() -> boxes.boxes().get(1));
        f = waitPosed("the dragged box's pose under its own EPC at the new place", dragged);
        assertThat(posedAt(f, dragged.epcHex(), dragged.x(), dragged.y(), 0.003).boundBy()).isNotNull();
        // The wheel over it turns it; its pose follows, still under its EPC.
        double poseYaw0 = posedAt(f, dragged.epcHex(), dragged.x(), dragged.y(), 0.003).pose().estimate().pose().yawDeg();
        robot.moveTo(fx(() -> plan.canvas().localToScreen(plan.toCanvas(dragged.x(), dragged.y())))).scroll(2, javafx.geometry.VerticalDirection.UP);
        double yaw = fx(() -> boxes.boxes().get(1).yawDeg());
        assertThat(Math.abs(turn(yaw - dragged.yawDeg()))).isGreaterThanOrEqualTo(5);
        waitForFrame("the turned box's pose", 60, fr -> {
            TagResult t = posedAt(fr, dragged.epcHex(), dragged.x(), dragged.y(), 0.003);
            return t != null && Math.abs(turn(t.pose().estimate().pose().yawDeg() - poseYaw0
                    - (yaw - dragged.yawDeg()))) < 1.5;
        });
        try {
            shootSmall(stage.getScene(), "table-by-hand.png");
        } catch (java.io.IOException e) {
            throw new AssertionError(e);
        }

        // The first box becomes the other product: another EPC (class 12346), bound by module; the old one departs.
        fxRun(() -> plan.select(first.index()));
        fxRun(() -> plan.productChoice().setValue(HandPlacedTable.Product.SMALL));
        waitUntil("the first box replaced by a small one", 10, () -> boxes.boxes().stream()
                .anyMatch(b -> b.product() == HandPlacedTable.Product.SMALL) && boxes.boxes().size() == 2);
        HandPlacedTable.Placed small = fx(() -> boxes.boxes().stream().filter(b -> b.product() == HandPlacedTable.Product.SMALL).findFirst().orElseThrow());
        assertThat(small.epcHex()).isNotEqualTo(first.epcHex());
        f = waitPosed("the small box bound with its pose", small);
        assertThat(posedAt(f, small.epcHex(), small.x(), small.y(), 0.003).boundBy()).isEqualTo("module");
        waitForFrame("the first box's old EPC departed", 30, fr -> !inField(fr, first.epcHex()));

        // Remove the dragged box: its EPC departs, the small one keeps its pose.
        fxRun(() -> plan.select(dragged.index()));
        click(robot, plan.removeBoxButton());
        waitUntil("one box left", 10, () -> boxes.boxes().size() == 1);
        waitForFrame("the removed box's EPC departed", 30, fr -> !inField(fr, dragged.epcHex()) && posedAt(fr, small.epcHex(), small.x(), small.y(), 0.003) != null);
        assertThat(fx(() -> plan.boxesDrawn())).isEqualTo(1);
        assertThat(swaps).isEmpty();
    }
}

package org.autoid.pose.app.gui;

import javafx.stage.Stage;
import org.autoid.pose.app.gui.model.FrameResult;
import org.autoid.pose.app.gui.model.TrackRow;
import org.autoid.pose.core.sim.TableScript;
import org.autoid.pose.core.track.AntennaZones;
import org.autoid.pose.station.TagResult;
import org.junit.jupiter.api.Test;
import org.testfx.framework.junit5.Start;

import java.util.List;

import static org.assertj.core.api.Assertions.assertThat;

/**
 * Issue 13, the window: two boxes on the simulated table, each marker in the live overlay labelled
 * with its EPC and track, the Tracks panel listing both with the binding's rule (or {@code ambiguous}
 * and its reason for identical boxes arriving together without zones), the table view drawing both.
 */
class GuiTableBoxesTest extends GuiTestSupport {
    static final String A = "urn:epc:id:gid:95100000.12345.1", B = "urn:epc:id:gid:95100000.12346.2", B_SAME = "urn:epc:id:gid:95100000.12345.2";

    @Start void start(Stage s) { open(s); }

    /** The Tracks panel is collapsed at start (the side panel keeps its layout); opened as an operator would. */
    private void expandTracks() {
        fxRun(() -> {
            javafx.scene.Node n = window.controller().tracks().table();
            while (n != null && !(n instanceof javafx.scene.control.TitledPane)) n = n.getParent();
            ((javafx.scene.control.TitledPane) n).setExpanded(true);
        });
    }

    /** Two boxes arriving {@code gapS} apart and then moving slowly on the demo's figure eight, no hand passes. */
    private void useTable(boolean sameClass, double gapS) {
        expandTracks();
        fxRun(() -> window.context().useStationTable(new TableScript.Options(2, sameClass, gapS, false, 600, 0, 1), AntennaZones.NONE));
        waitUntil("the simulated table's frames", 60, () -> {
            FrameResult f = window.context().model().getFrameResult();
            return f != null && "simulated table".equals(f.source());
        });
    }

    private static boolean boundPose(FrameResult f, String epc) {
        for (TagResult t : f.tags())
            if (t.epcText().equals(epc) && t.status() == TagResult.Status.OK && t.boundBy() != null && t.trackId() >= 0) return true;
        return false;
    }

    @Test
    void twoBoxesOfTwoClassesAreLabelledInTheOverlayAndListedWithTheirRule() throws Exception {
        useTable(false, 0.8);
        FrameResult f = waitForFrame("both boxes with a bound pose", 90, fr -> boundPose(fr, A) && boundPose(fr, B));
        assertThat(f.boxes()).hasSize(2);
        // The overlay writes the short EPC and the track beside each marker (checked at the paint after this frame).
        waitUntil("both markers labelled in the overlay", 60, () -> {
            window.controller().live().surface().repaint();
            List<String> l = window.controller().live().overlayLabels();
            return l.stream().anyMatch(s -> s.startsWith("12345.1 · T")) && l.stream().anyMatch(s -> s.startsWith("12346.2 · T"));
        });
        // The Tracks panel: both EPCs, distinct tracks, each with its rule — in one frame's rows (a row read a frame
        // later may be a state between poses: a track being born).
        List<List<TrackRow>> seen = new java.util.ArrayList<>();
        waitUntil("both tags bound in the Tracks panel", 60, () -> {
            List<TrackRow> rows = List.copyOf(window.controller().tracks().table().getItems());
            boolean both = rows.stream().anyMatch(r -> r.epc().equals(A) && r.bound()) && rows.stream().anyMatch(r -> r.epc().equals(B) && r.bound());
            if (both) seen.add(rows);
            return both;
        });
        List<TrackRow> rows = seen.get(seen.size() - 1);
        TrackRow a = rows.stream().filter(r -> r.epc().equals(A)).findFirst().orElseThrow();
        TrackRow b = rows.stream().filter(r -> r.epc().equals(B)).findFirst().orElseThrow();
        assertThat(a.trackId()).isNotEqualTo(b.trackId());
        assertThat(a.binding()).matches("bound by (module|arrival|zone).*");
        assertThat(b.binding()).matches("bound by (module|arrival|zone).*");
        // The table view drew both boxes' truth and found footprints.
        waitUntil("the table view draws both boxes", 30, () -> {
            window.controller().table().redraw();
            return window.controller().table().boxesDrawn() == 2 && window.controller().table().posesDrawn() == 2;
        });
        shootSmall(stage.getScene(), "table-two-boxes.png");
    }

    @Test
    void theTracksPanelsButtonStartsTheTableWithItsAntennaZones() {
        expandTracks();
        fxRun(() -> {
            window.controller().tracks().boxesSpinner().getValueFactory().setValue(2);
            window.controller().tracks().antennasSpinner().getValueFactory().setValue(2);
            window.controller().tracks().sameClassCheck().setSelected(false);
        });
        // The panel sits below the fold of the side panel's scroll pane: the button is fired, not clicked.
        fxRun(() -> window.controller().tracks().useTableButton().fire());
        waitUntil("the table source with two zones", 60, () -> window.context().tableSourceProperty().get()
                && window.context().tableZonesProperty().get().zones().size() == 2);
        waitUntil("both tags listed with a binding", 90, () -> {
            List<TrackRow> rows = window.controller().tracks().table().getItems();
            return rows.stream().anyMatch(r -> r.epc().equals(A) && r.bound()) && rows.stream().anyMatch(r -> r.epc().equals(B) && r.bound());
        });
        waitUntil("the table view draws both zones", 30, () -> { window.controller().table().redraw(); return window.controller().table().zonesDrawn() == 2; });
        assertThat(fx(() -> window.controller().table().sideChoice().isDisabled())).isTrue();
    }

    @Test
    void twoIdenticalBoxesArrivingTogetherWithoutZonesAreAmbiguousWithTheReason() {
        useTable(true, 0.01);
        waitUntil("both identical tags ambiguous in the Tracks panel", 90, () -> {
            List<TrackRow> rows = window.controller().tracks().table().getItems();
            return rows.size() == 2 && rows.stream().allMatch(r -> !r.bound() && r.binding().startsWith("ambiguous: ") && r.binding().length() > "ambiguous: ".length())
                    && rows.stream().anyMatch(r -> r.epc().equals(A)) && rows.stream().anyMatch(r -> r.epc().equals(B_SAME));
        });
        // No pose under either EPC: the overlay claims no marker for them.
        waitUntil("the markers say no EPC", 60, () -> {
            window.controller().live().surface().repaint();
            List<String> l = window.controller().live().overlayLabels();
            return !l.isEmpty() && l.stream().allMatch(s -> s.equals("no EPC"));
        });
    }
}

package org.autoid.pose.app.gui;

import javafx.scene.Node;
import javafx.scene.control.Label;
import javafx.scene.text.Text;
import javafx.stage.Stage;
import org.autoid.pose.app.gui.feed.SimulatedFeed.BoxPlacement;
import org.autoid.pose.app.gui.model.FrameResult;
import org.autoid.pose.core.geometry.Side;
import org.autoid.pose.core.pose.FrameStatus;
import org.autoid.pose.core.vision.image.RgbU8;
import org.autoid.pose.station.AutoIdChain.Outcome;
import org.autoid.pose.station.AutoIdChain.StepName;
import org.autoid.pose.station.AutoIdChain.Trace;
import org.autoid.pose.station.Station;
import org.junit.jupiter.api.Test;
import org.testfx.api.FxRobot;
import org.testfx.framework.junit5.Start;

import java.util.List;

import static org.assertj.core.api.Assertions.assertThat;

/** The teaching demo (docs/teaching.md): the Auto-ID chain, the classroom faults, pause and step, the status bar. */
class GuiTeachingTest extends GuiTestSupport {
    static final String SAMPLE = "urn:epc:id:gid:95100000.12345.1";

    @Start void start(Stage s) {
        open(s);
        // Monocle's headless screen is 1280×800: the stage fills it exactly (larger overflows its buffer)
        s.setX(0);
        s.setY(0);
        s.setWidth(1280);
        s.setHeight(800);
    }

    @Override protected GuiOptions options() {
        return super.options().withStart(new BoxPlacement(Side.TOP, 0.05, 0.0, 25));
    }

    private Trace completeTrace() {
        try {
            waitUntil("a complete Auto-ID chain", 20, () -> {
                Trace t = window.controller().autoId().trace();
                return t != null && t.failure().isEmpty();
            });
        } catch (AssertionError e) {
            throw new AssertionError(e.getMessage() + "; shown: " + fx(() -> window.controller().autoId().stateLabel().getText())
                    + "; trace " + fx(() -> window.controller().autoId().trace()) + "; field " + fx(() -> List.copyOf(window.context().model().readerField())), e);
        }
        return fx(() -> window.controller().autoId().trace());
    }

    private Trace failedTrace(StepName at) {
        waitUntil("the chain stopped at " + at, 20, () -> {
            Trace t = window.controller().autoId().trace();
            return t != null && t.failure().map(f -> f.name() == at).orElse(false);
        });
        return fx(() -> window.controller().autoId().trace());
    }

    private List<String> styleOf(StepName n) {
        return fx(() -> List.copyOf(window.controller().autoId().stepBox(n).getStyleClass()));
    }

    private FrameResult waitForStationPose() {
        return waitForFrame("a station pose", 20, f -> f.source().equals("simulator") && f.pose().status() == FrameStatus.OK);
    }

    @Test
    void theChainShowsEveryStepForTheSampleBox() throws Exception {
        fxRun(() -> window.controller().tabs().getSelectionModel().select(window.controller().autoIdTab()));
        Trace t = completeTrace();
        assertThat(t.steps()).extracting(s -> s.outcome()).containsOnly(Outcome.OK);
        assertThat(t.step(StepName.READER_REPLY).text()).startsWith("READ ANT,EPCID").contains("H" + t.epcHex()).contains("OK>");
        assertThat(t.bits()).extracting(f -> f.name()).containsExactly("header", "general manager number", "object class", "serial number");
        assertThat(t.step(StepName.PURE_URI).text()).startsWith(SAMPLE);
        assertThat(t.ons().records()).first().satisfies(v -> assertThat(v.reason()).startsWith("taken"));
        assertThat(t.pmlRead()).containsExactly("Length", "Width", "Height", "Module");
        for (StepName n : StepName.values()) assertThat(styleOf(n)).contains("step-ok");
        // the PML elements read are highlighted in the document shown
        long highlighted = fx(() -> window.controller().autoId().stepBox(StepName.PML_DOCUMENT).lookupAll(".pml-read").size());
        assertThat(highlighted).isEqualTo(4);
        shootSmall(stage.getScene(), "teaching-autoid.png");
    }

    @Test
    void aBrokenPmlStopsTheChainAtThePmlStepWithTheReason() throws Exception {
        fxRun(() -> window.controller().tabs().getSelectionModel().select(window.controller().autoIdTab()));
        completeTrace();
        fxRun(() -> window.controller().faults().brokenPml().fire());
        Trace t = failedTrace(StepName.PML_DOCUMENT);
        assertThat(t.failure().get().text()).contains("Height");
        assertThat(styleOf(StepName.PML_DOCUMENT)).contains("step-failed");
        assertThat(styleOf(StepName.DIMENSIONS)).contains("step-skipped");
        assertThat(styleOf(StepName.PML_URL)).contains("step-ok");
        shootSmall(stage.getScene(), "teaching-broken-pml.png");
        fxRun(() -> window.controller().faults().brokenPml().fire());
        assertThat(completeTrace().info().dimensions().height()).isEqualTo(0.05);
    }

    @Test
    void everyFaultChangesWhatTheViewsShowAndUndoingItRestoresThem() {
        completeTrace();
        waitForStationPose();
        FaultsController f = window.controller().faults();

        // ONS answers nothing: the chain stops at the NAPTR step
        fxRun(() -> f.onsSilent().fire());
        assertThat(failedTrace(StepName.NAPTR).failure().get().text()).contains("no NAPTR record");
        fxRun(() -> f.onsSilent().fire());
        completeTrace();

        // the tag out of the field: a state, not an error, in the live view; the chain waits for a tag
        fxRun(() -> f.tagOut().fire());
        waitUntil("the tag leaves the reader view", 15, () -> window.context().model().readerField().isEmpty());
        waitUntil("the no-tag state", 15, () -> window.controller().live().poseLabel().getText().startsWith("no tag in the reader's field"));
        assertThat(fx(() -> List.copyOf(window.controller().live().poseLabel().getStyleClass()))).contains(LiveViewController.POSE_STATE)
                .doesNotContain(LiveViewController.POSE_ERROR);
        waitUntil("the chain's no-tag state", 10, () -> window.controller().autoId().stateLabel().getText().equals(AutoIdController.NO_TAG));
        fxRun(() -> f.tagOut().fire());
        waitUntil("the tag back in the reader view", 15, () -> window.context().model().readerField().contains(SAMPLE));
        waitForStationPose();

        // every reply dropped: the reader fails and loses its connection; undone, it reconnects
        fxRun(() -> f.dropReplies().fire());
        waitUntil("the reader's failure shown", 20, () -> String.valueOf(window.context().model().getError()).startsWith("reader: "));
        waitUntil("the reader no longer connected", 20, () -> !window.context().model().readerStateProperty().get().startsWith("reader: CONNECTED"));
        fxRun(() -> f.dropReplies().fire());
        waitUntil("the reader connected again", 20, () -> window.context().model().readerStateProperty().get().startsWith("reader: CONNECTED"));
        waitUntil("the tag after the drops", 20, () -> window.context().model().readerField().contains(SAMPLE));
        waitForStationPose();

        // every second reply garbled: discarded with a clear line, the good replies keep the tag
        fxRun(() -> f.garbleReplies().fire());
        waitUntil("a garbled reply reported", 20, () -> String.valueOf(window.context().model().getError()).contains("discarded"));
        assertThat(fx(() -> window.context().model().readerField())).contains(SAMPLE);
        fxRun(() -> f.garbleReplies().fire());

        // motion blur on the camera: the marker's edges are smeared in the frames shown; undone, they are sharp again
        double sharp = edgeEnergy(waitForStationPose());
        fxRun(() -> f.motionBlur().fire());
        waitUntil("blurred frames", 20, () -> edgeEnergyNow() < 0.6 * sharp);
        fxRun(() -> f.motionBlur().fire());
        waitUntil("sharp frames again", 20, () -> edgeEnergyNow() > 0.8 * sharp);
        waitForStationPose();

        // a lamp's highlight beside the marker: clipped pixels next to it, and the station still reads it
        int clippedBefore = clippedNear(waitForStationPose());
        fxRun(() -> f.highlight().fire());
        waitUntil("the highlight in the frames", 20, () -> clippedNear(window.context().model().getFrameResult()) > clippedBefore + 20);
        FrameResult lit = waitForFrame("a pose under the highlight", 20, fr -> fr.pose().status() == FrameStatus.OK
                && clippedNear(fr) > clippedBefore + 20);
        assertThat(lit.pose().estimate().pose().sideUp().number).isEqualTo(1);
        fxRun(() -> f.highlight().fire());
        waitUntil("the highlight gone", 20, () -> clippedNear(window.context().model().getFrameResult()) <= clippedBefore + 5);
    }

    /** Green values at 250 or more around the marker (the highlight clips). */
    private static int clippedNear(FrameResult fr) {
        RgbU8 img = fr.frame();
        GroundTruthBox b = GroundTruthBox.around(fr);
        int n = 0;
        for (int y = b.y0; y < b.y1; y++)
            for (int x = b.x0; x < b.x1; x++) if ((img.data[img.offset + y * img.stride + 3 * x + 1] & 0xFF) >= 250) n++;
        return n;
    }

    @Test
    void pauseHoldsTheFrameAndStepAdvancesItByExactlyOne(FxRobot robot) throws Exception {
        waitForStationPose();
        click(robot, window.controller().live().pauseButton());
        Station st = fx(() -> window.context().station());
        // settled: nothing more is captured, and the frame on show is the last one processed
        waitUntil("the capture to stop", 15, () -> {
            long c0 = st.stats().captured();
            Thread.sleep(400);
            return st.stats().captured() == c0 && st.latestFrame() != null
                    && window.controller().live().shownFrame() == st.latestFrame().frame().seq();
        });
        long held = fx(() -> window.controller().live().shownFrame());
        long captured = st.stats().captured();
        assertThat(held).isPositive();
        assertThat(fx(() -> window.controller().live().frameLabel().getText())).isEqualTo("frame " + held);
        shootSmall(stage.getScene(), "teaching-paused.png");
        for (int i = 1; i <= 3; i++) {
            click(robot, window.controller().live().stepButton());
            long want = held + i;
            waitUntil("frame " + want + " after step " + i, 15, () -> window.controller().live().shownFrame() == want);
            assertThat(st.stats().captured()).isEqualTo(captured + i);
        }
        click(robot, window.controller().live().pauseButton());
        waitUntil("frames flow again", 15, () -> window.controller().live().shownFrame() > held + 5);
    }

    @Test
    void theStatusBarFitsAt1280x800() throws Exception {
        waitForStationPose();
        waitUntil("the reader connected", 15, () -> window.context().model().readerStateProperty().get().startsWith("reader: CONNECTED"));
        waitUntil("a layout at 1280 px", 10, () -> stage.getScene().getWidth() >= 1270);
        StatusBarController s = window.controller().status();
        for (Label l : fx(() -> List.of(s.fpsLabel(), s.stagesLabel(), s.cameraLabel(), s.readerLabel()))) {
            // lay the whole scene out first: the texts change every frame, and a label's width is its parent's doing
            String[] texts = fx(() -> { stage.getScene().getRoot().applyCss(); stage.getScene().getRoot().layout(); Node n = l.lookup(".text");
                return new String[] {n instanceof Text t ? t.getText() : null, l.getText()}; });
            assertThat(texts[0]).as("label text shown in full").isEqualTo(texts[1]);
            double right = fx(() -> l.localToScene(l.getBoundsInLocal()).getMaxX());
            assertThat(right).as(l.getText() + " inside the window").isLessThanOrEqualTo(fx(() -> stage.getScene().getWidth()));
            assertThat(fx(() -> l.getTooltip() == null ? "" : l.getTooltip().getText())).isNotNull();
        }
        assertThat(fx(() -> s.readerLabel().getText())).isEqualTo("reader: connected");
        assertThat(fx(() -> s.readerLabel().getTooltip().getText())).startsWith("reader: CONNECTED");
        // the pose is written once: below the image, not over it
        // (a frame may be a state between poses: a track reborn after a missed detection waits for a read)
        waitUntil("the pose below the image", 15, () -> window.controller().live().poseLabel().getText().matches("side 1 up\\s+x (49|50)\\.\\d .*"));
        shootSmall(stage.getScene(), "teaching-live.png");
    }

    private double edgeEnergyNow() {
        return edgeEnergy(fx(() -> window.context().model().getFrameResult()));
    }

    /** Mean squared neighbour difference (horizontal and vertical) of the green channel around the marker. */
    private static double edgeEnergy(FrameResult fr) {
        RgbU8 img = fr.frame();
        GroundTruthBox b = GroundTruthBox.around(fr);
        double sum = 0;
        long n = 0;
        for (int y = b.y0; y < b.y1 - 1; y++) {
            for (int x = b.x0; x < b.x1 - 1; x++) {
                int g = img.data[img.offset + y * img.stride + 3 * x + 1] & 0xFF;
                int gx = img.data[img.offset + y * img.stride + 3 * (x + 1) + 1] & 0xFF;
                int gy = img.data[img.offset + (y + 1) * img.stride + 3 * x + 1] & 0xFF;
                sum += (gx - g) * (gx - g) + (gy - g) * (gy - g);
                n++;
            }
        }
        return sum / Math.max(1, n);
    }

    /** The marker's image rectangle from the simulator's truth, with a margin. */
    private record GroundTruthBox(int x0, int y0, int x1, int y1) {
        static GroundTruthBox around(FrameResult fr) {
            double u = fr.truth() != null ? fr.truth().centre().u() : fr.frame().width / 2.0;
            double v = fr.truth() != null ? fr.truth().centre().v() : fr.frame().height / 2.0;
            int r = 60;
            return new GroundTruthBox(Math.max(0, (int) u - r), Math.max(0, (int) v - r),
                    Math.min(fr.frame().width, (int) u + r), Math.min(fr.frame().height, (int) v + r));
        }
    }
}

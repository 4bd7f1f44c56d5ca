package org.autoid.pose.app.gui;

import javafx.stage.Stage;
import org.autoid.pose.adapter.files.CameraFile;
import org.autoid.pose.app.gui.calib.CapturedView;
import org.autoid.pose.core.calib.CameraCalibrator;
import org.autoid.pose.core.geometry.CameraParams;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.testfx.api.FxRobot;
import org.testfx.framework.junit5.Start;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

/**
 * The calibration wizard in the window (docs/calibration.md, "Calibrating in the window"): the
 * simulated sheet captured through the simulator's camera and fitted back to it, saved and applied;
 * frames without the sheet flagged and refused with the reason, nothing to save.
 */
class GuiCalibrationTest extends GuiTestSupport {
    @Start void start(Stage s) { open(s); }

    private CalibrationController openWizard() {
        fxRun(() -> window.controller().calibrateItem().fire()); // the menu item's own handler
        CalibrationWizard w = fx(() -> window.controller().calibration());
        assertThat(w).isNotNull();
        assertThat(fx(w::showing)).isTrue();
        assertThat(fx(() -> w.stage().getOwner())).isSameAs(stage);
        // inside Monocle's 1280 × 800 screen (like a small laptop's)
        assertThat(fx(() -> w.stage().getX())).isBetween(0.0, 1280 - fx(() -> w.stage().getWidth()));
        assertThat(fx(() -> w.stage().getY())).isBetween(0.0, 800 - fx(() -> w.stage().getHeight()));
        return w.controller();
    }

    /** The simulator at 4 frames/s: a robot click waits for the FX thread, which also draws the main window on two cores. */
    @Override protected GuiOptions options() { return GuiOptions.defaults().withFps(4); }

    /** Captures one view: with the robot's click, or (quicker, the same handler) the button's {@code fire}. */
    private void capture(FxRobot robot, CalibrationController c, boolean click) {
        int before = fx(() -> c.session().views().size());
        waitUntil("the capture button enabled", 30, () -> !c.captureButton().isDisabled());
        if (click) click(robot, c.captureButton());
        else fxRun(() -> c.captureButton().fire());
        waitUntil("view " + (before + 1), 30, () -> c.session().views().size() == before + 1 && !c.session().busy());
    }

    private void calibrate(FxRobot robot, CalibrationController c, boolean click) {
        if (click) click(robot, c.calibrateButton());
        else fxRun(() -> c.calibrateButton().fire());
        waitUntil("the fit's outcome", 90, () -> !c.session().busy() && (c.session().result() != null || c.session().refusal() != null));
    }

    @Test
    void simulatedSheetViewsCalibrateBackToTheSimulatedCamera(FxRobot robot, @TempDir Path dir) throws Exception {
        waitForPose(15);
        long t0 = System.nanoTime();
        CalibrationController c = openWizard();
        // the window runs the simulator: the wizard offers the simulated sheet
        assertThat(fx(() -> c.simulatedRadio().isSelected())).isTrue();
        assertThat(fx(() -> c.saveButton().isDisabled())).isTrue();
        CameraParams truth = fx(() -> window.context().simulatedCamera());
        for (int i = 0; i < 5; i++) capture(robot, c, i == 0);
        List<CapturedView> views = fx(() -> List.copyOf(c.session().views()));
        for (CapturedView v : views) {
            assertThat(v.sheet().enough()).as(v.sheet().summary()).isTrue();
            assertThat(v.sheet().identified()).isGreaterThanOrEqualTo(8);
            assertThat(v.origin()).startsWith("simulated: sheet at");
        }
        assertThat(views.get(2).sheet().sheetZ()).isEqualTo(0.05);
        assertThat(views.get(2).origin()).contains("on a 50 mm block");
        assertThat(fx(() -> c.saveButton().isDisabled())).as("nothing to save before the fit").isTrue();
        long t1 = System.nanoTime();
        calibrate(robot, c, true);
        System.out.printf("wizard: 5 captures %.1f s, fit %.1f s%n", (t1 - t0) / 1e9, (System.nanoTime() - t1) / 1e9);
        assertThat(fx(() -> c.session().refusal())).isNull();
        CameraCalibrator.Result r = fx(() -> c.session().result());
        CameraParams fit = r.camera();
        assertThat(fit.heightM()).as("height_m").isCloseTo(truth.heightM(), within(0.001));
        assertThat(fit.tiltXDeg()).as("tilt_x_deg").isCloseTo(truth.tiltXDeg(), within(0.1));
        assertThat(fit.tiltYDeg()).as("tilt_y_deg").isCloseTo(truth.tiltYDeg(), within(0.1));
        assertThat(fit.fovXDeg()).as("fov_x_deg").isCloseTo(truth.fovXDeg(), within(0.1));
        assertThat(fit.lensK()).as("lens_k").isCloseTo(truth.lensK(), within(Math.abs(0.1 * truth.lensK())));
        // what the window shows is that fit: the report with every parameter's uncertainty and each view's RMS
        String report = fx(() -> c.reportArea().getText());
        assertThat(report).startsWith(String.format(java.util.Locale.ROOT, "reprojection RMS %.3f px, worst corner %.3f px", r.rmsPx(), r.maxErrorPx()))
                .contains(String.format(java.util.Locale.ROOT, "height_m    %.5f  ± %.5f", fit.heightM(), r.sigma().get("height_m")))
                .contains(String.format(java.util.Locale.ROOT, "tilt_x_deg  %.4f  ± ", fit.tiltXDeg()))
                .contains(String.format(java.util.Locale.ROOT, "fov_x_deg   %.4f  ± ", fit.fovXDeg()))
                .contains("view 5: sheet at");
        assertThat(fx(() -> c.resultLabel().getText())).startsWith("Accepted: reprojection RMS");
        // the selected view: its markers and, after the fit, one residual vector per identified corner
        fxRun(() -> c.viewList().getSelectionModel().select(2));
        int identified = views.get(2).sheet().identified();
        waitUntil("the residuals drawn", 5, () -> { c.preview().repaint(); return c.residualsDrawn() == 4 * identified; });

        fxRun(() -> c.viewList().getSelectionModel().select(4));
        Thread.sleep(200);
        shootSmall(fx(() -> window.controller().calibration().stage().getScene()), "gui-calibration.png");

        // save through the button (the file chooser replaced by a path) and use it in this window
        Path out = dir.resolve("camera.json");
        fxRun(() -> c.setSaveChooser(owner -> out));
        assertThat(fx(() -> c.saveButton().isDisabled())).isFalse();
        assertThat(fx(() -> c.useAfterSaveCheck().isSelected())).isTrue();
        click(robot, c.saveButton());
        waitUntil("the saved message", 5, () -> String.valueOf(c.messageLabel().getText()).startsWith("saved " + out));
        assertThat(CameraFile.read(out)).isEqualTo(fit);
        assertThat(Files.list(dir).map(p -> p.getFileName().toString())).containsExactly("camera.json"); // no temporary left
        waitUntil("the window uses the calibrated camera", 5, () -> window.context().cameraProperty().get().equals(fit));
        assertThat(fx(() -> window.controller().camera().field("height_m").getText())).isEqualTo(Double.toString(fit.heightM()));
        // a bad place to save: the reason, no crash, the fit kept
        fxRun(() -> c.setSaveChooser(owner -> dir.resolve("no/such/folder/camera.json")));
        fxRun(() -> c.saveButton().fire());
        waitUntil("the save error", 5, () -> String.valueOf(c.messageLabel().getText()).startsWith("camera.json not saved:"));
        assertThat(fx(() -> c.messageLabel().getText())).contains("does not exist");
        assertThat(fx(() -> c.session().result())).isSameAs(r);
    }

    @Test
    void framesWithoutTheSheetAreFlaggedAndRefusedWithTheReasonAndNothingToSave(FxRobot robot) {
        waitForPose(15);
        CalibrationController c = openWizard();
        // the live frame shows the box, not the sheet
        fxRun(() -> c.liveRadio().setSelected(true));
        capture(robot, c, true);
        capture(robot, c, false);
        for (CapturedView v : fx(() -> List.copyOf(c.session().views()))) {
            assertThat(v.sheet().enough()).as(v.sheet().summary()).isFalse();
            assertThat(v.origin()).startsWith("live: simulator");
        }
        assertThat(fx(() -> c.messageLabel().getText())).contains("view 2: ").contains("the fit needs at least 4 identified markers per view");
        assertThat(fx(() -> c.viewList().lookupAll(".calib-flagged").stream().filter(n -> n.isVisible()).count())).isGreaterThanOrEqualTo(2);

        calibrate(robot, c, true);
        assertThat(fx(() -> c.session().result())).isNull();
        String why = fx(() -> c.resultLabel().getText());
        assertThat(why).startsWith("Refused: view 1: only ").contains("sheet marker(s) identified, need at least 4");
        assertThat(why).doesNotContain("Exception").doesNotContain("\tat ");
        assertThat(fx(() -> c.reportArea().getText())).startsWith("refused: view 1");
        assertThat(fx(() -> c.saveButton().isDisabled())).isTrue();
        assertThat(fx(() -> c.useButton().isDisabled())).isTrue();

        // one simulated view: the lens k cannot be fitted, and the advice names the wizard's control
        fxRun(() -> c.removeAllButton().fire());
        waitUntil("no views", 5, () -> c.session().views().isEmpty());
        fxRun(() -> c.simulatedRadio().setSelected(true));
        capture(robot, c, false);
        calibrate(robot, c, false);
        assertThat(fx(() -> c.session().refusal())).contains("one view cannot fix the lens k").contains("“fix lens k”").doesNotContain("--lens-k");
        assertThat(fx(() -> c.saveButton().isDisabled())).isTrue();

        // bad input: a clear message, no fit started
        fxRun(() -> c.maxRmsField().setText("abc"));
        assertThat(fx(c::calibrate)).isFalse();
        assertThat(fx(() -> c.messageLabel().getText())).contains("max RMS must be a number of pixels > 0 (was 'abc')");
        assertThat(fx(() -> c.session().busy())).isFalse();
        fxRun(() -> { c.liveRadio().setSelected(true); c.raisedField().setText("-3"); });
        fxRun(() -> c.captureButton().fire());
        assertThat(fx(() -> c.messageLabel().getText())).startsWith("sheet raised by:").contains("'-3'");
        assertThat(fx(() -> c.session().views())).hasSize(1);
    }
}

package org.autoid.pose.core.calib;

import org.autoid.pose.core.geometry.CameraParams;
import org.autoid.pose.core.print.PageSize;
import org.autoid.pose.core.sim.SheetRenderer;
import org.autoid.pose.core.vision.MarkerDetector;
import org.autoid.pose.core.vision.image.RgbU8;
import org.junit.jupiter.api.Test;

import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

/** The pieces the CLI and the window share: a photo → {@link SheetView}, the simulated sheet's plan, the report's text. */
class SheetViewAndReportTest {
    static final CameraParams PAPER = CameraParams.paperRig();

    @Test
    void everyPlannedSimulatedViewIsIdentifiedAtItsTrueCorners() {
        List<SimulatedSheet.Placement> plan = SimulatedSheet.plan(PAPER, 6);
        assertThat(plan.stream().filter(p -> p.z() == SimulatedSheet.BLOCK_M)).hasSize(2);
        assertThat(SimulatedSheet.placement(PAPER, 7)).isEqualTo(plan.get(1));
        assertThat(plan.get(2).describe()).contains("on a 50 mm block");
        MarkerDetector det = new MarkerDetector();
        for (PageSize page : PageSize.values()) {
            CalibrationSheet sheet = CalibrationSheet.of(page);
            for (int i = 0; i < plan.size(); i++) {
                SheetRenderer.Result r = SimulatedSheet.render(sheet, PAPER, plan.get(i), false, 3 + i);
                SheetView v = SheetView.detect(det, sheet, r.image(), plan.get(i).z());
                assertThat(v.enough()).as("%s view %d: %s", page, i, v.summary()).isTrue();
                assertThat(v.identified()).isGreaterThanOrEqualTo(8).isLessThanOrEqualTo(v.detected().size());
                assertThat(v.width()).isEqualTo(320);
                assertThat(v.summary()).isEqualTo(v.detected().size() + " markers detected, " + v.identified() + " identified on the sheet");
                for (SheetMatcher.Match m : v.matches()) {
                    double[] truth = r.corners().get(m.marker().index());
                    assertThat(truth).isNotNull();
                    for (int k = 0; k < 8; k++) assertThat(m.seen().corners()[k]).isCloseTo(truth[k], within(0.5));
                }
                CameraCalibrator.View cv = v.toView("view " + (i + 1));
                assertThat(cv.name()).isEqualTo("view " + (i + 1));
                assertThat(cv.sheetZ()).isEqualTo(plan.get(i).z());
                assertThat(cv.markers()).hasSize(v.identified());
            }
        }
    }

    @Test
    void aLightPrintIsReadWithTheLightPolarity() {
        CalibrationSheet sheet = CalibrationSheet.of(PageSize.A4);
        SheetRenderer.Result r = SimulatedSheet.render(sheet, PAPER, SimulatedSheet.placement(PAPER, 0), true, 1);
        SheetView v = SheetView.detect(new MarkerDetector(org.autoid.pose.core.vision.DetectorConfig.defaults()
                .withPolarity(org.autoid.pose.core.vision.Polarity.LIGHT)), sheet, r.image(), 0);
        assertThat(v.enough()).as(v.summary()).isTrue();
    }

    @Test
    void anImageWithoutTheSheetGivesAnEmptyViewThatIsNotEnough() {
        RgbU8 grey = new RgbU8(320, 240);
        java.util.Arrays.fill(grey.data, (byte) 120);
        SheetView v = SheetView.detect(new MarkerDetector(), CalibrationSheet.of(PageSize.LETTER), grey, 0.02);
        assertThat(v.detected()).isEmpty();
        assertThat(v.enough()).isFalse();
        assertThat(v.summary()).isEqualTo("0 markers detected, 0 identified on the sheet");
        assertThat(v.toView("x").markers()).isEmpty();
        assertThat(v.toView("x").sheetZ()).isEqualTo(0.02);
    }

    @Test
    void theReportHasEveryParameterWithItsUncertaintyAndEveryView() {
        CameraParams c = new CameraParams(320, 240, 0.55002, 39.9926, CameraParams.squarePixelFovY(39.9926, 320, 240), 4.9992, -0.0007, -0.05097, 160, 120);
        Map<String, Double> sigma = new LinkedHashMap<>();
        sigma.put("height_m", 0.00079); sigma.put("tilt_x_deg", 0.0171); sigma.put("tilt_y_deg", 0.0262); sigma.put("fov_x_deg", 0.0547);
        CameraCalibrator.Result r = new CameraCalibrator.Result(c, 0.103, 0.341, sigma, List.of(new double[] {0.0481, 0, 90}, new double[] {-0.09, 0.07, 3}),
                List.of(0.166, 0.09), 125, 8, List.of(List.of(), List.of()));
        List<String> lines = CalibrationReport.lines(r);
        assertThat(lines).containsExactly(
                "reprojection RMS 0.103 px, worst corner 0.341 px, 125 markers (500 corners), 8 iterations",
                "height_m    0.55002  ± 0.00079",
                "tilt_x_deg  4.9992  ± 0.0171",
                "tilt_y_deg  -0.0007  ± 0.0262",
                "fov_x_deg   39.9926  ± 0.0547  (fov_y_deg 30.5311: square pixels)",
                "lens_k      -0.05097  ± (fixed)",
                "cx, cy      160.00, 120.00  ± (fixed), (fixed)",
                "view 1: sheet at x 0.0481 m, y 0.0000 m, yaw 90.00°, RMS 0.166 px",
                "view 2: sheet at x -0.0900 m, y 0.0700 m, yaw 3.00°, RMS 0.090 px");
    }
}

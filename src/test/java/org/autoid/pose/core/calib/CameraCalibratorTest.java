package org.autoid.pose.core.calib;

import org.autoid.pose.core.geometry.BoxDimensions;
import org.autoid.pose.core.geometry.CameraParams;
import org.autoid.pose.core.geometry.ExactCamera;
import org.autoid.pose.core.geometry.PoseSolver;
import org.autoid.pose.core.geometry.Side;
import org.autoid.pose.core.geometry.Vec3;
import org.autoid.pose.core.pose.FramePose;
import org.autoid.pose.core.pose.FrameStatus;
import org.autoid.pose.core.pose.PoseFinder;
import org.autoid.pose.core.sim.GroundTruth;
import org.autoid.pose.core.sim.RenderedScene;
import org.autoid.pose.core.sim.SceneRenderer;
import org.autoid.pose.core.sim.SceneSpec;
import org.autoid.pose.core.sim.SceneSuites;
import org.autoid.pose.core.sim.SheetRenderer;
import org.autoid.pose.core.vision.DetectionResult;
import org.autoid.pose.core.vision.MarkerDetector;
import org.junit.jupiter.api.Test;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.SplittableRandom;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

/**
 * Calibration on rendered views of the calibration sheet through known cameras (the renderer's
 * sheet mode: detection, identification and the fit all run on pixels), then poses measured with
 * the calibrated camera against the true one; and the refusals, on synthetic corner observations.
 */
class CameraCalibratorTest {
    static CameraParams cam(int w, int h, double hm, double fov, double tx, double ty, double k) {
        return CameraParams.of(w, h, hm, fov, CameraParams.squarePixelFovY(fov, w, h), tx, ty, k);
    }

    /** The paper's rig (5° tilt, 320 × 240): two of its five views have the sheet on a 50 mm block. */
    static final CameraParams PAPER = CameraParams.paperRig();
    static final double[] PAPER_Z = {0, 0, 0.05, 0, 0.05};
    static final CameraParams VGA_A = cam(640, 480, 0.60, 50, 10, -6, -0.08);
    static final CameraParams VGA_B = cam(640, 480, 0.45, 45, 12, 6, -0.03);

    static void assertClose(CameraParams fit, CameraParams truth) {
        assertThat(fit.heightM()).as("height_m").isCloseTo(truth.heightM(), within(0.001));
        assertThat(fit.tiltXDeg()).as("tilt_x_deg").isCloseTo(truth.tiltXDeg(), within(0.1));
        assertThat(fit.tiltYDeg()).as("tilt_y_deg").isCloseTo(truth.tiltYDeg(), within(0.1));
        assertThat(fit.fovXDeg()).as("fov_x_deg").isCloseTo(truth.fovXDeg(), within(0.1));
        assertThat(fit.fovYDeg()).as("fov_y_deg").isCloseTo(truth.fovYDeg(), within(0.1));
        assertThat(fit.lensK()).as("lens_k").isCloseTo(truth.lensK(), within(Math.abs(0.1 * truth.lensK())));
    }

    static CameraCalibrator.Result calibrate(CameraParams truth, List<CameraCalibrator.View> views) {
        CameraCalibrator.Result r = CameraCalibrator.calibrate(truth.width(), truth.height(), views, CameraCalibrator.Options.defaults());
        System.out.printf("calibrated %s%n  truth     %s%n  RMS %.3f px, σ %s%n", r.camera(), truth, r.rmsPx(), r.sigma());
        return r;
    }

    @Test
    void recoversThePaperRigWithTwoViewsOnABlock() {
        CameraCalibrator.Result r = calibrate(PAPER, CalibrationViews.views(PAPER, 5, 11, PAPER_Z));
        assertClose(r.camera(), PAPER);
        assertThat(r.rmsPx()).isLessThan(0.3);
        assertThat(r.sigma().get("height_m")).isLessThan(0.001);
    }

    @Test
    void recoversTiltedVgaCamerasFromFlatViews() {
        for (CameraParams c : List.of(VGA_A, VGA_B)) {
            CameraCalibrator.Result r = calibrate(c, CalibrationViews.views(c, 6, 21));
            assertClose(r.camera(), c);
            assertThat(r.rmsPx()).isLessThan(0.3);
            assertThat(r.sheetPoses()).hasSize(6);
        }
    }

    @Test
    void identifiesEverySheetMarkerCorrectly() {
        double[] fp = CalibrationViews.footprint(VGA_A);
        SheetRenderer.Result r = SheetRenderer.render(CalibrationViews.spec(VGA_A, fp[0] + 0.05, fp[1] - 0.03, 200, 0, 5));
        var seen = new MarkerDetector().detect(r.image()).markers();
        List<SheetMatcher.Match> ms = SheetMatcher.match(CalibrationViews.SHEET, seen);
        long inView = r.corners().stream().filter(java.util.Objects::nonNull).count();
        assertThat(ms.size()).isGreaterThanOrEqualTo((int) inView - 2).isGreaterThan(20);
        for (SheetMatcher.Match m : ms) {
            double[] truth = r.corners().get(m.marker().index());
            assertThat(truth).as("marker %d is in view", m.marker().index()).isNotNull();
            double[] got = m.seen().corners();
            for (int i = 0; i < 8; i++) assertThat(got[i]).isCloseTo(truth[i], within(0.5));
        }
    }

    /** Poses of rendered boxes, solved with the calibrated camera, are as accurate as with the true camera. */
    @Test
    void posesWithTheCalibratedCameraAreAsGoodAsWithTheTrueOne() {
        for (CameraParams c : List.of(PAPER, VGA_B)) {
            List<CameraCalibrator.View> views = c == PAPER ? CalibrationViews.views(c, 5, 31, PAPER_Z) : CalibrationViews.views(c, 6, 31);
            CameraParams fit = CameraCalibrator.calibrate(c.width(), c.height(), views, CameraCalibrator.Options.defaults()).camera();
            PoseFinder trueF = new PoseFinder(new PoseSolver(new ExactCamera(c), 0.12)), fitF = new PoseFinder(new PoseSolver(new ExactCamera(fit), 0.12));
            BoxDimensions box = SceneSuites.paperBox();
            SplittableRandom rng = new SplittableRandom(7);
            List<Double> eTrue = new ArrayList<>(), eFit = new ArrayList<>(), yTrue = new ArrayList<>(), yFit = new ArrayList<>();
            MarkerDetector det = new MarkerDetector();
            for (int i = 0; i < 30; i++) {
                Side side = Side.of(rng.nextInt(1, 7));
                double yaw = rng.nextDouble(0, 360);
                double[] xy = SceneSuites.placeMarkerInFrame(c, box, side, yaw, rng);
                SceneSpec spec = SceneSpec.builder().camera(c).box(box).resting(side, xy[0], xy[1], yaw).noiseSigma(2).blurSigma(0.5).seed(rng.nextLong()).build();
                RenderedScene sc = SceneRenderer.render(spec);
                GroundTruth gt = sc.truth();
                DetectionResult d = det.detect(sc.image());
                FramePose a = trueF.find(d, box), b = fitF.find(d, box);
                assertThat(a.status()).isEqualTo(FrameStatus.OK);
                assertThat(b.status()).isEqualTo(FrameStatus.OK);
                Vec3 t = gt.pose().centre();
                eTrue.add(Math.hypot(a.estimate().pose().centre().x() - t.x(), a.estimate().pose().centre().y() - t.y()));
                eFit.add(Math.hypot(b.estimate().pose().centre().x() - t.x(), b.estimate().pose().centre().y() - t.y()));
                yTrue.add(angle(a.estimate().pose().yawDeg(), gt.pose().yawDeg()));
                yFit.add(angle(b.estimate().pose().yawDeg(), gt.pose().yawDeg()));
            }
            double pt = p95(eTrue), pf = p95(eFit);
            System.out.printf("%dx%d: position p95 true camera %.3f mm, calibrated %.3f mm; yaw p95 %.3f° / %.3f°%n",
                    c.width(), c.height(), pt * 1000, pf * 1000, p95(yTrue), p95(yFit));
            assertThat(pf).isLessThanOrEqualTo(pt + 0.0002);
            assertThat(p95(yFit)).isLessThanOrEqualTo(p95(yTrue) + 0.1);
        }
    }

    static double angle(double a, double b) { return Math.abs(((a - b) % 360 + 540) % 360 - 180); }

    static double p95(List<Double> v) {
        double[] s = v.stream().mapToDouble(Double::doubleValue).sorted().toArray();
        return s[(int) Math.ceil(0.95 * s.length) - 1];
    }

    // ---- refusals, on exact synthetic observations ----

    /** Corners of every marker in view, projected exactly; the sheet bent to z = sag · (2X / 0.186)² (its ends lifted by sag). */
    static List<CameraCalibrator.View> synthetic(CameraParams c, int n, double sag) {
        ExactCamera ex = new ExactCamera(c);
        double[] fp = CalibrationViews.footprint(c);
        List<CameraCalibrator.View> out = new ArrayList<>();
        double[][] cs = {{-3.5, -1.5}, {3.5, -1.5}, {3.5, 1.5}, {-3.5, 1.5}};
        for (int v = 0; v < n; v++) {
            double[] s = CalibrationViews.SPREAD[v % CalibrationViews.SPREAD.length];
            double x = fp[0] + s[0] * fp[2], y = fp[1] + s[1] * fp[3], yaw = Math.toRadians(s[2]);
            List<CameraCalibrator.Corners> ms = new ArrayList<>();
            for (CalibrationSheet.Placed p : CalibrationViews.SHEET.markers()) {
                double[] k = new double[8];
                boolean ok = true;
                for (int i = 0; i < 4 && ok; i++) {
                    double sx = p.x() + cs[i][0] * CalibrationSheet.MODULE_M, sy = p.y() + cs[i][1] * CalibrationSheet.MODULE_M;
                    Vec3 w = SheetRenderer.sheetToWorld(sx, sy, x, y, yaw, sag * Math.pow(2 * sx / 0.186, 2));
                    double[] px = ex.project(w);
                    ok = px != null && px[0] > 0 && px[1] > 0 && px[0] < c.width() && px[1] < c.height();
                    if (ok) { k[2 * i] = px[0]; k[2 * i + 1] = px[1]; }
                }
                if (ok) ms.add(new CameraCalibrator.Corners(p, k));
            }
            out.add(new CameraCalibrator.View("view" + v, ms, 0));
        }
        return out;
    }

    @Test
    void exactObservationsGiveTheExactCamera() {
        CameraCalibrator.Result r = CameraCalibrator.calibrate(640, 480, synthetic(VGA_A, 5, 0), CameraCalibrator.Options.defaults());
        assertThat(r.rmsPx()).isLessThan(1e-3);
        assertThat(r.camera().heightM()).isCloseTo(VGA_A.heightM(), within(1e-6));
        assertThat(r.camera().tiltXDeg()).isCloseTo(VGA_A.tiltXDeg(), within(1e-4));
        assertThat(r.camera().tiltYDeg()).isCloseTo(VGA_A.tiltYDeg(), within(1e-4));
        assertThat(r.camera().fovXDeg()).isCloseTo(VGA_A.fovXDeg(), within(1e-4));
        assertThat(r.camera().lensK()).isCloseTo(VGA_A.lensK(), within(1e-5));
    }

    @Test
    void refusesABentSheet() {
        // The grid's ends curled up by 10 mm: the residuals cannot be absorbed by the camera (RMS about 1.3 px).
        assertThatThrownBy(() -> CameraCalibrator.calibrate(640, 480, synthetic(VGA_A, 5, 0.010), CameraCalibrator.Options.defaults()))
                .isInstanceOf(CalibrationException.class).hasMessageContaining("not flat").hasMessageContaining("RMS");
        // 3 mm: the RMS (0.4 px) passes, but the bent sheet inflates the uncertainties, and the refusal says why.
        assertThatThrownBy(() -> CameraCalibrator.calibrate(640, 480, synthetic(VGA_A, 5, 0.003), CameraCalibrator.Options.defaults()))
                .isInstanceOf(CalibrationException.class).hasMessageContaining("do not constrain").hasMessageContaining("is it flat?");
    }

    @Test
    void refusesOneViewWhenKIsFittedButNotWhenKIsGiven() {
        List<CameraCalibrator.View> one = synthetic(VGA_B, 1, 0);
        assertThatThrownBy(() -> CameraCalibrator.calibrate(640, 480, one, CameraCalibrator.Options.defaults()))
                .isInstanceOf(CalibrationException.class).hasMessageContaining("one view").hasMessageContaining("keep k fixed")
                .satisfies(e -> {
                    // the advice is a typed setting, which each front end names (the command line: --lens-k)
                    assertThat(((CalibrationException) e).reason()).isEqualTo(CalibrationException.Reason.ONE_VIEW_FOR_LENS_K);
                    assertThat(((CalibrationException) e).settings()).containsExactly(CalibrationException.Setting.LENS_K);
                    assertThat(e.getMessage()).doesNotContain("--");
                });
        CameraCalibrator.Result r = CameraCalibrator.calibrate(640, 480, one, CameraCalibrator.Options.defaults().withFixedK(VGA_B.lensK()));
        assertThat(r.camera().lensK()).isEqualTo(VGA_B.lensK());
        assertThat(r.camera().heightM()).isCloseTo(VGA_B.heightM(), within(1e-5));
        assertThat(r.sigma()).doesNotContainKey("lens_k");
    }

    @Test
    void refusesTooFewMarkers() {
        List<CameraCalibrator.View> views = synthetic(VGA_A, 3, 0);
        CameraCalibrator.View v0 = views.get(0);
        List<CameraCalibrator.View> cut = new ArrayList<>(views);
        cut.set(0, new CameraCalibrator.View(v0.name(), v0.markers().subList(0, 3), 0));
        assertThatThrownBy(() -> CameraCalibrator.calibrate(640, 480, cut, CameraCalibrator.Options.defaults()))
                .isInstanceOf(CalibrationException.class).hasMessageContaining("view0: only 3 sheet marker(s)");
        List<CameraCalibrator.View> few = new ArrayList<>();
        for (CameraCalibrator.View v : views) few.add(new CameraCalibrator.View(v.name(), v.markers().subList(0, 5), 0));
        assertThat(few.stream().mapToInt(v -> v.markers().size()).sum()).isEqualTo(15);
        // 15 markers pass the count (clustered in the top rows they constrain little: fix k and the height for this check).
        CameraCalibrator.calibrate(640, 480, few, CameraCalibrator.Options.defaults().withFixedK(VGA_A.lensK()).withFixedHeight(VGA_A.heightM()));
        List<CameraCalibrator.View> fewer = few.subList(0, 2);
        assertThatThrownBy(() -> CameraCalibrator.calibrate(640, 480, fewer, CameraCalibrator.Options.defaults()))
                .isInstanceOf(CalibrationException.class).hasMessageContaining("only 10 sheet markers");
    }

    @Test
    void refusesAnUntiltedCameraUnlessTheHeightIsGiven() {
        CameraParams flat = cam(640, 480, 0.55, 45, 0, 0, -0.05);
        List<CameraCalibrator.View> views = synthetic(flat, 5, 0);
        assertThatThrownBy(() -> CameraCalibrator.calibrate(640, 480, views, CameraCalibrator.Options.defaults()))
                .isInstanceOf(CalibrationException.class).hasMessageContaining("do not constrain").hasMessageContaining("height_m");
        CameraCalibrator.Result r = CameraCalibrator.calibrate(640, 480, views, CameraCalibrator.Options.defaults().withFixedHeight(0.55));
        assertThat(r.camera().fovXDeg()).isCloseTo(45, within(1e-3));
        assertThat(r.sigma()).doesNotContainKey("height_m");
    }

    @Test
    void aKnownSheetOriginIsKeptAndTheRestFits() {
        List<CameraCalibrator.View> views = synthetic(VGA_A, 4, 0);
        double[] fp = CalibrationViews.footprint(VGA_A);
        double[] s = CalibrationViews.SPREAD[0];
        double[] origin = {fp[0] + s[0] * fp[2], fp[1] + s[1] * fp[3], s[2]};
        CameraCalibrator.Result r = CameraCalibrator.calibrate(640, 480, views, CameraCalibrator.Options.defaults().withSheetOrigin(origin));
        assertThat(r.sheetPoses().get(0)).containsExactly(origin[0], origin[1], origin[2]);
        assertThat(r.camera().tiltXDeg()).isCloseTo(VGA_A.tiltXDeg(), within(1e-4));
        // A wrong origin (5 cm off) cannot be reconciled with the views.
        double[] wrong = {origin[0] + 0.05, origin[1], origin[2]};
        assertThatThrownBy(() -> CameraCalibrator.calibrate(640, 480, views, CameraCalibrator.Options.defaults().withSheetOrigin(wrong)))
                .isInstanceOf(CalibrationException.class);
        assertThat(Arrays.stream(r.sheetPoses().get(1)).allMatch(Double::isFinite)).isTrue();
    }

    /** The per-marker residuals are the fit's own: they give its RMS, per-view RMS and worst corner, and point at a misplaced corner. */
    @Test
    void residualsLocateAMisplacedCorner() {
        List<CameraCalibrator.View> views = new ArrayList<>(synthetic(VGA_A, 4, 0));
        CameraCalibrator.View v1 = views.get(1);
        List<CameraCalibrator.Corners> ms = new ArrayList<>(v1.markers());
        double[] k = ms.get(2).corners().clone();
        k[2] += 3.0; // corner 1 of the view's third marker, 3 px to the right
        ms.set(2, new CameraCalibrator.Corners(ms.get(2).marker(), k));
        views.set(1, new CameraCalibrator.View(v1.name(), ms, 0));
        CameraCalibrator.Result r = CameraCalibrator.calibrate(640, 480, views, CameraCalibrator.Options.defaults().withMaxRms(5));
        assertThat(r.residuals()).hasSize(4);
        double all = 0;
        int corners = 0;
        for (int v = 0; v < 4; v++) {
            List<CameraCalibrator.MarkerResidual> rv = r.residuals().get(v);
            assertThat(rv).hasSize(views.get(v).markers().size());
            double vs = 0;
            for (int m = 0; m < rv.size(); m++) {
                assertThat(rv.get(m).marker()).isEqualTo(views.get(v).markers().get(m).marker());
                assertThat(rv.get(m).observed()).containsExactly(views.get(v).markers().get(m).corners());
                for (int c = 0; c < 4; c++) vs += rv.get(m).errorPx(c) * rv.get(m).errorPx(c);
            }
            assertThat(Math.sqrt(vs / (4 * rv.size()))).isCloseTo(r.viewRmsPx().get(v), within(1e-9));
            all += vs;
            corners += 4 * rv.size();
        }
        assertThat(Math.sqrt(all / corners)).isCloseTo(r.rmsPx(), within(1e-9));
        CameraCalibrator.MarkerResidual bad = r.residuals().get(1).get(2);
        assertThat(bad.maxErrorPx()).isEqualTo(r.maxErrorPx()).isGreaterThan(2.0);
        assertThat(bad.errorPx(1)).isEqualTo(bad.maxErrorPx());
        // the model puts the corner back to the left of where it was "detected"
        assertThat(bad.predicted()[2] - bad.observed()[2]).isLessThan(-2.0);
        assertThat(r.residuals().get(0).get(0).maxErrorPx()).isLessThan(0.5);
    }
}

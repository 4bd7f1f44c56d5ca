package org.autoid.pose.core.vision;

import org.autoid.pose.core.geometry.CameraParams;
import org.autoid.pose.core.geometry.Side;
import org.autoid.pose.core.pose.ErrorTable;
import org.autoid.pose.core.sim.GroundTruth;
import org.autoid.pose.core.sim.RenderedScene;
import org.autoid.pose.core.sim.SceneRenderer;
import org.autoid.pose.core.sim.SceneSpec;
import org.autoid.pose.core.sim.SceneSuites;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.SplittableRandom;

import static org.assertj.core.api.Assertions.assertThat;

/**
 * The detector on rendered scenes through the paper's camera (tilt 5°, k = -0.05): every side ×
 * yaw over the full circle × positions over the frame × both polarities, at 320×240 and 640×480.
 * Side correct in every detection; the detection rate and image-space errors are printed.
 */
class RenderedDetectionTest {

    @ParameterizedTest(name = "{0}x{1} {2}")
    @CsvSource({"320,240,LIGHT", "320,240,DARK", "640,480,LIGHT", "640,480,DARK"})
    void everySideAngleAndPosition(int w, int h, Polarity polarity) {
        CameraParams cam = CameraParams.paperRig().withSize(w, h);
        SplittableRandom rng = new SplittableRandom(w * 31L + polarity.ordinal());
        MarkerDetector det = new MarkerDetector();
        int frames = 0, detected = 0, wrongSide = 0;
        List<Double> centreErr = new ArrayList<>(), angleErr = new ArrayList<>();
        List<String> misses = new ArrayList<>();
        for (Side side : Side.values())
            for (int yaw = 0; yaw < 360; yaw += 30)
                for (int pos = 0; pos < 2; pos++) {
                    double yawDeg = yaw + rng.nextDouble(0, 30);
                    double[] xy = SceneSuites.placeMarkerInFrame(cam, SceneSuites.paperBox(), side, yawDeg, rng);
                    SceneSpec spec = SceneSpec.builder().camera(cam).box(SceneSuites.paperBox()).resting(side, xy[0], xy[1], yawDeg)
                            .polarity(polarity).noiseSigma(2).blurSigma(0.5).seed(rng.nextLong()).build();
                    RenderedScene scene = SceneRenderer.render(spec);
                    GroundTruth gt = scene.truth();
                    DetectionResult r = det.detect(scene.image());
                    frames++;
                    MarkerObservation best = nearest(r, gt);
                    if (best == null) { misses.add(side + " yaw " + (int) yawDeg + ": " + r.rejections()); continue; }
                    detected++;
                    if (best.side() != side.number) wrongSide++;
                    centreErr.add(Math.hypot(best.u() - gt.centreU(), best.v() - gt.centreV()));
                    angleErr.add(Math.abs(ErrorTable.angleDiff(best.angleImgDeg(), gt.angleImgDeg())));
                }
        double[] ce = ErrorTable.stats(centreErr.stream().mapToDouble(Double::doubleValue).toArray());
        double[] ae = ErrorTable.stats(angleErr.stream().mapToDouble(Double::doubleValue).toArray());
        System.out.printf(Locale.ROOT, "[detection %dx%d %s] %d/%d detected (%.1f %%), wrong sides %d, centre err px median %.3f p95 %.3f max %.3f, angle err deg median %.3f p95 %.3f max %.3f%n",
                w, h, polarity, detected, frames, 100.0 * detected / frames, wrongSide, ce[0], ce[1], ce[2], ae[0], ae[1], ae[2]);
        assertThat(wrongSide).as("wrong sides").isZero();
        assertThat((double) detected / frames).as("detection rate; misses: %s", misses).isGreaterThanOrEqualTo(0.99);
        assertThat(ce[2]).as("worst centre error, px").isLessThan(0.5);
        assertThat(ae[1]).as("p95 angle error, deg").isLessThan(0.5);
    }

    /** The detection nearest the true up marker; null if none within 3 px. */
    static MarkerObservation nearest(DetectionResult r, GroundTruth gt) {
        MarkerObservation best = null;
        double bd = 3;
        for (MarkerObservation m : r.markers()) {
            double d = Math.hypot(m.u() - gt.centreU(), m.v() - gt.centreV());
            if (d < bd) { bd = d; best = m; }
        }
        return best;
    }

    /**
     * Motion of 1.1–1.8 modules (5–8 px at the paper rig): the cell sampler alone read 79 % at 5 px
     * and 3 % at 8 px; through the blur model nearly all are read, precisely, and never wrongly.
     */
    /** Detections of the motion-blur suite's scenes re-rendered with each given blur length. */
    private record BlurRun(int frames, int detected, int wrong, double[] centreErr, double[] angleErr) {
        static BlurRun of(double[] lengths, int perLength, long seed) {
            MarkerDetector det = new MarkerDetector();
            int wrong = 0, detected = 0, frames = 0;
            List<Double> ce = new ArrayList<>(), ae = new ArrayList<>();
            for (double blur : lengths)
                for (SceneSpec s0 : SceneSuites.suite(SceneSuites.MOTION_BLUR, perLength, seed)) {
                    RenderedScene scene = SceneRenderer.render(s0.toBuilder().motion(blur, s0.motion().angleDeg()).build());
                    MarkerObservation m = nearest(det.detect(scene.image()), scene.truth());
                    frames++;
                    if (m == null) continue;
                    detected++;
                    if (m.side() != scene.truth().sideUp()) wrong++;
                    ce.add(Math.hypot(m.u() - scene.truth().centreU(), m.v() - scene.truth().centreV()));
                    ae.add(Math.abs(ErrorTable.angleDiff(m.angleImgDeg(), scene.truth().angleImgDeg())));
                }
            return new BlurRun(frames, detected, wrong, ErrorTable.stats(ce.stream().mapToDouble(Double::doubleValue).toArray()),
                    ErrorTable.stats(ae.stream().mapToDouble(Double::doubleValue).toArray()));
        }
    }

    /**
     * Motion of 1.1–1.8 modules (5–8 px at the paper rig): the cell sampler alone read 79 % at 5 px
     * and 3 % at 8 px; through the blur model nearly all are read, precisely, and never wrongly.
     */
    @Test
    void motionBlurUpToTwoModulesIsReadPreciselyAndNeverWrongly() {
        BlurRun r = BlurRun.of(new double[] {5, 6, 8}, 60, 11);
        System.out.printf(Locale.ROOT, "[motion blur 5-8 px] %d of %d detected, %d wrong sides, centre err px p95 %.3f max %.3f, angle err deg p95 %.3f%n",
                r.detected(), r.frames(), r.wrong(), r.centreErr()[1], r.centreErr()[2], r.angleErr()[1]);
        assertThat(r.wrong()).as("wrong sides").isZero();
        assertThat((double) r.detected() / r.frames()).as("detection rate").isGreaterThanOrEqualTo(0.95);
        assertThat(r.centreErr()[1]).as("p95 centre error, px").isLessThan(0.3);
        assertThat(r.angleErr()[1]).as("p95 angle error, deg").isLessThan(0.5);
    }

    /** Beyond what the blur model searches (2.4 modules) markers may be lost, but a side is never misread. */
    @Test
    void motionBlurBeyondTwoModulesNeverReadsAWrongSide() {
        BlurRun r = BlurRun.of(new double[] {10, 12, 14}, 40, 13);
        System.out.printf(Locale.ROOT, "[motion blur 10-14 px] %d of %d detected, %d wrong sides%n", r.detected(), r.frames(), r.wrong());
        assertThat(r.wrong()).as("wrong sides").isZero();
        assertThat(r.frames()).isEqualTo(120);
    }

    @Test
    void emptyTablesWithClutterAndTextGiveNoDetection() {
        MarkerDetector det = new MarkerDetector();
        int fp = 0;
        List<SceneSpec> specs = SceneSuites.suite(SceneSuites.EMPTY_TABLE, 120, 99);
        for (SceneSpec s : specs) if (det.detect(SceneRenderer.render(s).image()).found()) fp++;
        System.out.printf(Locale.ROOT, "[false positives] %d of %d cluttered empty tables%n", fp, specs.size());
        assertThat(fp).isZero();
    }

    @Test
    void verticalFaceMarkersUnderStrongTiltAreNeverReportedAsTheUpSide() {
        MarkerDetector det = new MarkerDetector();
        int frames = 0, wrong = 0;
        for (SceneSpec s : SceneSuites.suite(SceneSuites.STRONG_TILT, 120, 5)) {
            RenderedScene scene = SceneRenderer.render(s);
            for (MarkerObservation m : det.detect(scene.image()).markers()) {
                // Anything reported away from the up marker's centre is a side face's marker.
                if (Math.hypot(m.u() - scene.truth().centreU(), m.v() - scene.truth().centreV()) > 3) wrong++;
            }
            frames++;
        }
        assertThat(frames).isEqualTo(120);
        assertThat(wrong).as("side-face markers reported").isZero();
    }
}

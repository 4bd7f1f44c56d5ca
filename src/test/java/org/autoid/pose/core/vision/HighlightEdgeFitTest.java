package org.autoid.pose.core.vision;

import org.autoid.pose.core.geometry.CameraParams;
import org.autoid.pose.core.geometry.ExactCamera;
import org.autoid.pose.core.geometry.PoseSolver;
import org.autoid.pose.core.geometry.Side;
import org.autoid.pose.core.pose.FramePose;
import org.autoid.pose.core.pose.FrameStatus;
import org.autoid.pose.core.pose.PoseFinder;
import org.autoid.pose.core.sim.GroundTruth;
import org.autoid.pose.core.sim.RealLight;
import org.autoid.pose.core.sim.RenderedScene;
import org.autoid.pose.core.sim.SceneRenderer;
import org.autoid.pose.core.sim.SceneSpec;
import org.autoid.pose.core.sim.SceneSuites;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.SplittableRandom;

import static org.assertj.core.api.Assertions.assertThat;

/**
 * Where a highlight beside the marker puts its edges (issue 12, n12h). A highlight beyond one end
 * washes that short edge out; it used to be rebuilt at 7:3 of the long edges' spacing, which an
 * oblique view puts up to a quarter module off, and is now placed from the read cells' own
 * transitions ({@link WashedEdgeFit}). A highlight beyond an end also lifts the quiet zone there:
 * the frame band's end check no longer takes that for a broken frame.
 */
class HighlightEdgeFitTest {

    /**
     * Every side × both polarities, four scenes each, a strong highlight (peak ≥ 250) beyond an
     * end: at most one marker missed and the centre within 0.06 module at the 90th percentile
     * (main: 2 and 3 of 48 missed, p90 0.081 and 0.093 module; now 0.018 and 0.009).
     */
    @ParameterizedTest(name = "{0}x{1}")
    @CsvSource({"320,240", "640,480"})
    void aCentreBesideAHighlightAtTheEndIsWithinAFewHundredthsOfAModule(int w, int h) {
        CameraParams cam = CameraParams.paperRig().withSize(w, h);
        SplittableRandom rng = new SplittableRandom(12_0 + w);
        MarkerDetector det = new MarkerDetector();
        List<Double> errors = new ArrayList<>();
        List<String> misses = new ArrayList<>();
        int wrong = 0;
        double module = 0;
        for (Polarity polarity : new Polarity[] {Polarity.LIGHT, Polarity.DARK})
            for (Side side : Side.values())
                for (int k = 0; k < 4; k++) {
                    double yaw = rng.nextDouble(0, 360);
                    double[] xy = SceneSuites.placeMarkerInFrame(cam, SceneSuites.paperBox(), side, yaw, rng);
                    SceneSpec spec = SceneSpec.builder().camera(cam).box(SceneSuites.paperBox()).resting(side, xy[0], xy[1], yaw)
                            .polarity(polarity).noiseSigma(2).blurSigma(w >= 640 ? 0.8 : 0.5).seed(rng.nextLong()).build();
                    // Strong highlights (peak ≥ 250) wash the end out: draw until one is.
                    SceneSpec.Highlight hl;
                    do hl = RealLight.besideMarker(spec, RealLight.Beside.END, rng); while (hl.peak() < 250);
                    spec = spec.toBuilder().highlight(hl).build();
                    RenderedScene scene = SceneRenderer.render(spec);
                    GroundTruth gt = scene.truth();
                    module = gt.modulePx();
                    MarkerObservation m = RenderedDetectionTest.nearest(det.detect(scene.image()), gt);
                    if (m == null) { misses.add(polarity + " side " + side.number + " yaw " + (int) yaw); continue; }
                    if (m.side() != side.number) wrong++;
                    errors.add(Math.hypot(m.u() - gt.centreU(), m.v() - gt.centreV()) / gt.modulePx());
                }
        double[] e = errors.stream().mapToDouble(Double::doubleValue).sorted().toArray();
        double p90 = e[(int) (0.9 * (e.length - 1))], median = e[e.length / 2];
        System.out.printf(Locale.ROOT, "[highlight at the end %dx%d] %d of %d read, %d wrong, centre error median %.3f, p90 %.3f, max %.3f module (module %.1f px)%n",
                w, h, e.length, e.length + misses.size(), wrong, median, p90, e[e.length - 1], module);
        assertThat(wrong).as("wrong sides").isZero();
        assertThat(misses).as("markers not read").hasSizeLessThanOrEqualTo(1);
        assertThat(p90).as("centre error p90 (modules)").isLessThan(0.06);
    }

    /**
     * The {@code highlight} scenes (seed 2002, as {@code pose accuracy} draws them) that main
     * missed — highlights beyond an end lifting the quiet zone there ("frame band broken"), large
     * highlights at a corner or long edge behind which the marker's own rectangle was not among
     * the second path's first four, an end saturated through (no edge profile with contrast) —
     * are now read, and read right.
     */
    @ParameterizedTest(name = "{0}x{1} scenes {2}")
    @CsvSource({"320,240,'196 284 317 343 466'", "640,480,'16 21 29 36 49 68 177 211 230 236 243 251 287 311 317 343 360 381 412 445 446 479 490'"})
    void highlightScenesMainMissedAreReadRight(int w, int h, String scenes) {
        List<SceneSpec> specs = SceneSuites.suite(SceneSuites.HIGHLIGHT, 500, 2002, w, h);
        PoseFinder finder = new PoseFinder(new PoseSolver(new ExactCamera(specs.get(0).camera()), PoseSolver.DEFAULT_MODULE_TOLERANCE));
        MarkerDetector det = new MarkerDetector();
        List<String> notRead = new ArrayList<>(), wrong = new ArrayList<>();
        for (String n : scenes.split(" ")) {
            SceneSpec s = specs.get(Integer.parseInt(n));
            RenderedScene scene = SceneRenderer.render(s);
            FramePose fp = finder.find(det.detect(scene.image()), s.box());
            if (fp.status() != FrameStatus.OK) notRead.add("#" + n + " " + fp.status().word + ": " + fp.message());
            else if (fp.estimate().pose().sideUp().number != scene.truth().sideUp())
                wrong.add("#" + n + " read side " + fp.estimate().pose().sideUp().number + ", truth " + scene.truth().sideUp());
        }
        System.out.printf(Locale.ROOT, "[highlight scenes main missed %dx%d] %d of %d read%n", w, h,
                scenes.split(" ").length - notRead.size(), scenes.split(" ").length);
        assertThat(wrong).as("wrong sides").isEmpty();
        assertThat(notRead).as("not read, of %s", Arrays.toString(scenes.split(" "))).isEmpty();
    }
}

package org.autoid.pose.core.pose;

import org.autoid.pose.adapter.image.RenderedScenes;
import org.autoid.pose.core.geometry.ExactCamera;
import org.autoid.pose.core.geometry.PaperCamera;
import org.autoid.pose.core.geometry.PoseSolver;
import org.autoid.pose.core.sim.RenderedScene;
import org.autoid.pose.core.sim.SceneSpec;
import org.autoid.pose.core.sim.SceneSuites;
import org.autoid.pose.core.vision.DetectionResult;
import org.autoid.pose.core.vision.MarkerDetector;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.junit.jupiter.api.Test;

import static org.assertj.core.api.Assertions.assertThat;

/**
 * The module check as the last guard against a misplaced rectangle (docs/pose.md, "Why 8 %"): the scenes of the
 * glare suites, out of sample, where a halo pulled an edge of the marker's rectangle out and the cells read through
 * it gave another side, with the module 9.3–12 % off. At 12 % each was a wrong side; now each is refused. (Two more of
 * the seven, seed 13 #402 and #431 at 640×480, no longer reach the pose finder: the detector refuses their quads under
 * glare, opposite edges 56–66 % apart; RealLightDetectionTest.)
 */
class ModuleGuardTest {
    @ParameterizedTest(name = "{0} seed {1} #{2} at {3}x{4}")
    @CsvSource({
            "real-light, 31, 24, 320, 240",
            "highlight-cells, 13, 72, 320, 240",
            "highlight-cells, 13, 207, 320, 240",
            "highlight-cells, 13, 207, 640, 480",
            "highlight-cells, 31, 260, 640, 480"})
    void aRectangleAHaloPulledOutReadsNoSideAtAll(String suite, long seed, int index, int w, int h) {
        SceneSpec spec = SceneSuites.suite(suite, index + 1, seed, w, h).get(index);
        RenderedScene r = RenderedScenes.renderWithJpeg(spec);
        DetectionResult d = new MarkerDetector().detect(r.image());
        FramePose exact = new PoseFinder(new PoseSolver(new ExactCamera(spec.camera()), PoseSolver.DEFAULT_MODULE_TOLERANCE)).find(d, spec.box());
        if (exact.status() == FrameStatus.OK)
            assertThat(exact.estimate().pose().sideUp().number).as("read: %s", exact.message()).isEqualTo(r.truth().sideUp());
        // the same reading at the old 12 %: a side that is not the one up (what the guard is for)
        FramePose loose = new PoseFinder(new PoseSolver(new ExactCamera(spec.camera()), 0.12)).find(d, spec.box());
        assertThat(loose.status()).isEqualTo(FrameStatus.OK);
        assertThat(loose.estimate().pose().sideUp().number).isNotEqualTo(r.truth().sideUp());
        assertThat(loose.estimate().moduleFit()).isBetween(0.08, 0.12);
    }

    @Test
    void eachModelHasItsDefault() {
        var cam = SceneSuites.suite("nominal", 1, 1, 320, 240).get(0).camera();
        assertThat(PoseSolver.defaultModuleTolerance(new ExactCamera(cam))).isEqualTo(0.08);
        assertThat(PoseSolver.defaultModuleTolerance(new PaperCamera(cam))).isEqualTo(0.12);
    }
}

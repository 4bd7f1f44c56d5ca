package org.autoid.pose.core.vision;

import org.autoid.pose.core.geometry.ExactCamera;
import org.autoid.pose.core.geometry.PoseSolver;
import org.autoid.pose.core.pose.FramePose;
import org.autoid.pose.core.pose.FrameStatus;
import org.autoid.pose.core.pose.PoseFinder;
import org.autoid.pose.core.sim.RenderedScene;
import org.autoid.pose.core.sim.SceneRenderer;
import org.autoid.pose.core.sim.SceneSpec;
import org.autoid.pose.core.sim.SceneSuites;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

import java.util.ArrayList;
import java.util.List;

import static org.assertj.core.api.Assertions.assertThat;

/**
 * A highlight over the cells (issue 12, suite {@code highlight-cells}): the scenes of
 * {@code pose accuracy --count 500 --suite highlight-cells [--size 640x480]} (seed 2002) that read a
 * wrong side before the reader refused clipped cells and cells brighter than the frame band. Most
 * are a half-module lamp spot that clips a dark cell and the band beside it, which looks, locally,
 * like an overexposed light cell. No marker the detector returns may carry a wrong side; a frame
 * not read must say the marker was seen but its cells were unreadable.
 */
class HighlightOverCellsTest {

    @ParameterizedTest(name = "{0}x{1} scenes {2}")
    @CsvSource({
            "320,240,'39 95 100 135 193 263 405 438 440'",
            "640,480,'95 100 135 193 263 291 401 440'"})
    void scenesThatOnceReadAWrongSideNeverDo(int w, int h, String scenes) {
        List<SceneSpec> specs = SceneSuites.suite(SceneSuites.HIGHLIGHT_CELLS, 500, 2002, w, h);
        MarkerDetector det = new MarkerDetector();
        List<String> wrong = new ArrayList<>(), unclear = new ArrayList<>();
        for (String n : scenes.split(" ")) {
            SceneSpec s = specs.get(Integer.parseInt(n));
            RenderedScene scene = SceneRenderer.render(s);
            DetectionResult d = det.detect(scene.image());
            // Every marker returned near the truth must carry the true side (there is only one box).
            for (MarkerObservation m : d.markers())
                if (Math.hypot(m.u() - scene.truth().centreU(), m.v() - scene.truth().centreV()) < 3 * scene.truth().modulePx()
                        && m.side() != scene.truth().sideUp())
                    wrong.add("#" + n + ": side " + m.side() + ", truth " + scene.truth().sideUp());
            FramePose fp = new PoseFinder(new PoseSolver(new ExactCamera(s.camera()), PoseSolver.DEFAULT_MODULE_TOLERANCE)).find(d, s.box());
            if (fp.status() == FrameStatus.OK) {
                if (fp.estimate().pose().sideUp().number != scene.truth().sideUp()) wrong.add("#" + n + ": pose side " + fp.estimate().pose().sideUp().number);
            } else if (!(fp.status() == FrameStatus.NO_MARKER && fp.message().contains("marker seen") && fp.message().contains("cells unreadable")))
                unclear.add("#" + n + ": " + fp.status().word + ": " + fp.message());
        }
        assertThat(wrong).as("wrong sides").isEmpty();
        assertThat(unclear).as("misses that do not say the cells were unreadable").isEmpty();
    }
}

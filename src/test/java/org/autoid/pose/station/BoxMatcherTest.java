package org.autoid.pose.station;

import org.autoid.pose.core.geometry.BoxDimensions;
import org.autoid.pose.core.geometry.ExactCamera;
import org.autoid.pose.core.geometry.PoseSolver;
import org.autoid.pose.core.geometry.Side;
import org.autoid.pose.core.pose.BoxMatcher;
import org.autoid.pose.core.pose.FramePose;
import org.autoid.pose.core.pose.FrameStatus;
import org.autoid.pose.core.pose.PoseFinder;
import org.autoid.pose.core.sim.RenderedScene;
import org.autoid.pose.core.sim.SceneRenderer;
import org.autoid.pose.core.sim.SceneSpec;
import org.autoid.pose.core.vision.DetectionResult;
import org.autoid.pose.core.vision.MarkerDetector;
import org.autoid.pose.core.vision.image.RgbU8;
import org.junit.jupiter.api.Test;

import java.util.List;

import static org.assertj.core.api.Assertions.assertThat;

/**
 * Two boxes in the field and two markers in view: matched by module when the modules differ,
 * ambiguous (never guessed) when they are the same. The frame with two boxes is composited from
 * two renders over the same clean table (the renderer draws one box).
 */
class BoxMatcherTest {
    static final SceneSpec BASE = SimulatedStation.scene(640, 480, 0);

    static RgbU8 twoBoxes(SceneSpec a, SceneSpec b) {
        RgbU8 table = SceneRenderer.render(a.toBuilder().boxVisible(false).build()).image();
        RgbU8 ia = SceneRenderer.render(a).image(), ib = SceneRenderer.render(b).image();
        RgbU8 out = new RgbU8(table.width, table.height);
        for (int i = 0; i < out.data.length; i++) {
            byte t = table.data[i];
            out.data[i] = ib.data[i] != t ? ib.data[i] : ia.data[i];
        }
        return out;
    }

    private static PoseFinder finder() {
        return new PoseFinder(new PoseSolver(new ExactCamera(BASE.camera()), 0.12));
    }

    @Test
    void differentModulesAreMatchedEachToItsBox() {
        BoxDimensions small = new BoxDimensions(0.10, 0.05, 0.05, 0.005);
        BoxDimensions big = new BoxDimensions(0.16, 0.09, 0.05, 0.009);
        SceneSpec a = BASE.toBuilder().box(small).resting(Side.TOP, -0.06, 0.03, 30).build();
        SceneSpec b = BASE.toBuilder().box(big).resting(Side.TOP, 0.12, -0.03, 200).build();
        DetectionResult det = new MarkerDetector().detect(twoBoxes(a, b));
        assertThat(det.markers()).hasSize(2);
        List<FramePose> r = new BoxMatcher(finder()).match(det, List.of(small, big));
        assertThat(r).extracting(FramePose::status).containsExactly(FrameStatus.OK, FrameStatus.OK);
        RenderedScene ta = SceneRenderer.render(a), tb = SceneRenderer.render(b);
        assertThat(r.get(0).estimate().pose().centre().minus(ta.truth().pose().centre()).norm()).isLessThan(0.001);
        assertThat(r.get(1).estimate().pose().centre().minus(tb.truth().pose().centre()).norm()).isLessThan(0.0015);
        // The same frame with only the small box in the field: the big box's marker is not its.
        List<FramePose> one = new BoxMatcher(finder()).match(det, List.of(small));
        assertThat(one.get(0).status()).isEqualTo(FrameStatus.OK);
    }

    @Test
    void theSameModuleIsReportedAsAmbiguousNotGuessed() {
        BoxDimensions box = new BoxDimensions(0.10, 0.05, 0.05, 0.005);
        SceneSpec a = BASE.toBuilder().box(box).resting(Side.TOP, -0.06, 0.03, 30).build();
        SceneSpec b = BASE.toBuilder().box(box).resting(Side.TOP, 0.12, -0.03, 200).build();
        DetectionResult det = new MarkerDetector().detect(twoBoxes(a, b));
        assertThat(det.markers()).hasSize(2);
        List<FramePose> r = new BoxMatcher(finder()).match(det, List.of(box, box));
        assertThat(r).extracting(FramePose::status).containsExactly(FrameStatus.AMBIGUOUS, FrameStatus.AMBIGUOUS);
        // One marker in view, two same-module boxes in the field: which one is it? Not known.
        DetectionResult onlyA = new MarkerDetector().detect(SceneRenderer.render(a).image());
        List<FramePose> r2 = new BoxMatcher(finder()).match(onlyA, List.of(box, box));
        assertThat(r2).extracting(FramePose::status).containsExactly(FrameStatus.AMBIGUOUS, FrameStatus.AMBIGUOUS);
        assertThat(r2.get(0).message()).contains("also fits box [2]");
    }
}

package org.autoid.pose.core.pose;

import org.autoid.pose.core.geometry.BoxDimensions;
import org.autoid.pose.core.geometry.ExactCamera;
import org.autoid.pose.core.geometry.PoseSolver;
import org.autoid.pose.core.geometry.Side;
import org.autoid.pose.core.sim.GroundTruth;
import org.autoid.pose.core.sim.SceneRenderer;
import org.autoid.pose.core.sim.SceneSpec;
import org.autoid.pose.core.vision.MarkerDetector;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.EnumSource;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

/**
 * Issue 13, point 8: a box narrower (Width) than it is tall gets marker.md's module
 * {@code min(L/9, W/9, H/5)}, so the marker fits sides 5 and 6 too, and every side facing up is read
 * and gives a pose with the right side.
 */
class VariableGeometryTest {
    static final BoxDimensions NARROW = BoxDimensions.of(0.08, 0.04, 0.05);

    @ParameterizedTest
    @EnumSource(Side.class)
    void everySideOfANarrowBoxIsReadAndPosed(Side up) {
        assertThat(NARROW.module()).isCloseTo(0.04 / 9, within(1e-12));
        for (Side s : Side.values()) {
            double[] e = s.faceEdges(NARROW);
            assertThat(9 * NARROW.module()).as("side %d along", s.number).isLessThanOrEqualTo(e[0] + 1e-12);
            assertThat(5 * NARROW.module()).as("side %d across", s.number).isLessThanOrEqualTo(e[1] + 1e-12);
        }
        SceneSpec spec = SceneSpec.builder().box(NARROW).resting(up, 0.04, 0.01, 25).supersampling(3).build();
        GroundTruth truth = SceneRenderer.groundTruth(spec);
        assertThat(truth.markerInFrame()).isTrue();
        var det = new MarkerDetector().detect(SceneRenderer.render(spec).image());
        FramePose fp = new PoseFinder(new PoseSolver(new ExactCamera(spec.camera()), 0.12)).find(det, NARROW);
        assertThat(fp.status()).as(fp.message()).isEqualTo(FrameStatus.OK);
        assertThat(fp.marker().side()).isEqualTo(up.number);
        assertThat(fp.estimate().pose().centre().minus(truth.pose().centre()).norm()).isLessThan(0.002);
    }
}

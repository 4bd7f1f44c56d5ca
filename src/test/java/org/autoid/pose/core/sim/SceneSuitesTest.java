package org.autoid.pose.core.sim;

import org.autoid.pose.core.vision.Polarity;
import org.junit.jupiter.api.Test;

import java.util.List;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

class SceneSuitesTest {

    @Test
    void everySuiteKeepsTheUpMarkerInTheFrameAndIsDeterministic() {
        for (String name : SceneSuites.names()) {
            List<SceneSpec> a = SceneSuites.suite(name, 30, 5);
            assertThat(a).hasSize(30);
            assertThat(SceneSuites.suite(name, 30, 5)).isEqualTo(a);
            assertThat(SceneSuites.suite(name, 30, 6)).isNotEqualTo(a);
            for (SceneSpec s : a) {
                GroundTruth gt = SceneRenderer.groundTruth(s.toBuilder().boxVisible(true).build());
                assertThat(gt.markerInFrame()).as(name).isTrue();
            }
        }
    }

    @Test
    void suitesHaveTheirCharacter() {
        assertThat(SceneSuites.noisyJpeg(5, 1)).allMatch(s -> s.jpegQuality() == 70 && s.noiseSigma() >= 6);
        assertThat(SceneSuites.darkPolarity(5, 1)).allMatch(s -> s.polarity() == Polarity.DARK);
        assertThat(SceneSuites.vga(5, 1)).allMatch(s -> s.camera().width() == 640 && s.camera().height() == 480);
        assertThat(SceneSuites.strongTilt(20, 1)).allMatch(s -> Math.abs(s.camera().tiltXDeg()) >= 15 && Math.abs(s.camera().tiltXDeg()) <= 20);
        assertThat(SceneSuites.motionBlur(5, 1)).allMatch(s -> s.motion().active());
        assertThat(SceneSuites.gradientShadow(5, 1)).allMatch(s -> s.shadow().active() && s.gradient().strength() > 0);
        assertThat(SceneSuites.suite("empty-table", 5, 1)).allMatch(s -> !s.boxVisible() && s.clutter().any());
        for (SceneSpec s : SceneSuites.smallModules(20, 1))
            assertThat(SceneRenderer.groundTruth(s).modulePx()).isCloseTo(3.5, within(0.45));
        for (SceneSpec s : SceneSuites.nominal(20, 1)) assertThat(s.box().module()).isEqualTo(0.005);
        // Sides and yaws vary.
        assertThat(SceneSuites.nominal(60, 2).stream().map(s -> s.pose().sideUp()).distinct().count()).isEqualTo(6);
        // Suites with the same seed do not share their scenes.
        assertThat(SceneSuites.nominal(5, 3).get(0).pose().yawDeg()).isNotEqualTo(SceneSuites.darkPolarity(5, 3).get(0).pose().yawDeg());
    }

    @Test
    void unknownSuiteIsRejected() {
        assertThatThrownBy(() -> SceneSuites.suite("nope", 1, 1)).hasMessageContaining("nominal");
    }
}

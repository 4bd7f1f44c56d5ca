package org.autoid.pose.app.gui;

import org.autoid.pose.core.geometry.CameraParams;
import org.autoid.pose.core.geometry.Side;
import org.autoid.pose.core.sim.RealLight;
import org.autoid.pose.core.sim.SceneSpec;
import org.autoid.pose.core.sim.SceneSuites;
import org.junit.jupiter.api.Test;

import java.util.SplittableRandom;

import static org.assertj.core.api.Assertions.assertThat;

/**
 * The classroom's camera faults as a scene effect: the lamp's highlight is the one
 * {@link RealLight#besideMarker} places with the fixed seed, placed once per placement of the box
 * (frames of one placement differ only in their seed), placed again when the box moves.
 */
class CameraFaultsTest {
    static final CameraParams CAM = CameraParams.paperRig().withSize(320, 240);

    static SceneSpec placed(Side side, double yaw, long placementSeed) {
        double[] xy = SceneSuites.placeMarkerInFrame(CAM, SceneSuites.paperBox(), side, yaw, new SplittableRandom(placementSeed));
        return SceneSpec.builder().camera(CAM).box(SceneSuites.paperBox()).resting(side, xy[0], xy[1], yaw).build();
    }

    @Test
    void theHighlightIsPlacedOncePerPlacementAndAgainWhenTheBoxMoves() {
        CameraFaults faults = new CameraFaults(false, true);
        SceneSpec here = placed(Side.TOP, 30, 1);
        SceneSpec frame1 = faults.apply(here.toBuilder().seed(101).build());
        SceneSpec frame2 = faults.apply(here.toBuilder().seed(102).build());
        SceneSpec.Highlight expected = RealLight.besideMarker(here, RealLight.Beside.END, new SplittableRandom(7));
        assertThat(frame1.highlight()).isEqualTo(expected);
        assertThat(frame2.highlight()).as("the same placement's next frame: the cached highlight").isSameAs(frame1.highlight());
        assertThat(frame2.seed()).isEqualTo(102);

        SceneSpec there = placed(Side.FRONT, 120, 2);
        SceneSpec moved = faults.apply(there.toBuilder().seed(103).build());
        assertThat(moved.highlight()).isEqualTo(RealLight.besideMarker(there, RealLight.Beside.END, new SplittableRandom(7)))
                .isNotEqualTo(expected);
        assertThat(faults.apply(here.toBuilder().seed(104).build()).highlight()).as("back where it was").isEqualTo(expected);
    }

    @Test
    void blurAloneAddsMotionAndNoHighlight() {
        SceneSpec spec = new CameraFaults(true, false).apply(placed(Side.TOP, 0, 3));
        assertThat(spec.motion()).isEqualTo(new SceneSpec.MotionBlur(CameraFaults.BLUR_PX, CameraFaults.BLUR_DEG));
        assertThat(spec.highlight()).isEqualTo(SceneSpec.Highlight.NONE);
    }

    @Test
    void noBoxOnTheTableIsNothingToLight() {
        CameraFaults faults = new CameraFaults(true, true);
        SceneSpec empty = faults.apply(placed(Side.TOP, 0, 4).toBuilder().boxVisible(false).build());
        assertThat(empty.highlight()).isEqualTo(SceneSpec.Highlight.NONE);
        assertThat(empty.motion().lengthPx()).isEqualTo(CameraFaults.BLUR_PX);
    }
}

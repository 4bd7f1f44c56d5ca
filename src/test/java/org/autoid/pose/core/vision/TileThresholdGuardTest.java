package org.autoid.pose.core.vision;

import org.autoid.pose.adapter.image.RenderedScenes;
import org.autoid.pose.core.sim.RenderedScene;
import org.autoid.pose.core.sim.SceneSpec;
import org.autoid.pose.core.sim.SceneSuites;
import org.junit.jupiter.api.Test;

import static org.assertj.core.api.Assertions.assertThat;

/** A weak reading through the tile thresholds is the table's texture, not a marker (MarkerDetector.MIN_LOCAL_QUALITY). */
class TileThresholdGuardTest {
    @Test
    void anEmptyTablesTextureReadThroughTheTileThresholdsIsNoMarker() {
        // out of sample: the 3cb5156 detector read side 6 here, module 2.24 px at quality 0.12, threshold LOCAL
        SceneSpec spec = SceneSuites.suite(SceneSuites.EMPTY_TABLE, 354, 31, 640, 480).get(353);
        RenderedScene r = RenderedScenes.renderWithJpeg(spec);
        assertThat(r.truth()).isNull();
        DetectionResult d = new MarkerDetector().detect(r.image());
        assertThat(d.markers()).isEmpty();
    }
}

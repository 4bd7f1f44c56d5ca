package org.autoid.pose.core.vision;

import org.autoid.pose.adapter.image.RenderedScenes;
import org.autoid.pose.core.sim.RenderedScene;
import org.autoid.pose.core.sim.SceneSpec;
import org.autoid.pose.core.sim.SceneSuites;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

import java.util.ArrayList;
import java.util.List;

import static org.assertj.core.api.Assertions.assertThat;

/**
 * A detector keeps its buffers (and, on tracked frames, what it followed) from frame to frame; on whole
 * frames none of that may change what it reads. One detector reused over a suite's scenes must read
 * each scene exactly as a fresh detector does: the same markers, sides and corners to the last bit
 * (`accuracy` reuses one detector per suite, the station one per detection thread).
 */
class DetectorReuseTest {
    @ParameterizedTest(name = "{0} at {1}x{2}")
    @CsvSource({"highlight, 320, 240", "real-light, 640, 480", "nominal, 640, 480", "gradient-shadow, 320, 240"})
    void aReusedDetectorReadsEverySceneAsAFreshOne(String suite, int w, int h) {
        MarkerDetector reused = new MarkerDetector();
        List<String> differ = new ArrayList<>();
        int found = 0, i = -1;
        for (SceneSpec spec : SceneSuites.suite(suite, 40, 2002, w, h)) {
            i++;
            RenderedScene r = RenderedScenes.renderWithJpeg(spec);
            DetectionResult a = reused.detect(r.image());
            DetectionResult b = new MarkerDetector().detect(r.image());
            if (a.markers().size() != b.markers().size()) {
                differ.add(i + ": " + a.markers().size() + " markers reused, " + b.markers().size() + " fresh");
                continue;
            }
            for (int m = 0; m < a.markers().size(); m++) {
                MarkerObservation x = a.markers().get(m), y = b.markers().get(m);
                if (x.side() != y.side() || !java.util.Arrays.equals(x.corners(), y.corners()))
                    differ.add(i + ": marker " + m + " side " + x.side() + "/" + y.side());
            }
            if (!b.markers().isEmpty()) found++;
        }
        assertThat(found).as("scenes with a marker").isGreaterThan(30);
        assertThat(differ).as("scenes read differently by the reused detector").isEmpty();
    }
}

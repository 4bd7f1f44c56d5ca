package org.autoid.pose.core.vision;

import org.autoid.pose.core.sim.SceneRenderer;
import org.autoid.pose.core.sim.SceneSpec;
import org.autoid.pose.core.sim.SceneSuites;
import org.autoid.pose.core.vision.image.GrayU8;
import org.autoid.pose.core.vision.image.RgbU8;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

import java.util.Arrays;

import static org.assertj.core.api.Assertions.assertThat;

/**
 * Coarse to fine converts full-resolution gray only in windows around the candidates (issue 16).
 * Every reader must look only inside them: the same frames are detected once with the gray buffer
 * filled with a 0/255 checkerboard before each frame (anything read outside a window is that
 * garbage) and once with it holding the whole frame's gray; the markers and the rejections must
 * be the same to the last bit. Suites with blur (the blur model's region) and glare (the guards,
 * the ladder, the second path) are in, at 320×240 (step 2, then full), 640×480 (step 4, then 2) and 1280×720
 * (step 6, then 2; glare: step 2).
 */
class CoarseWindowTest {
    @ParameterizedTest(name = "{0} at {1}x{2}")
    @CsvSource({"nominal,640,480,8", "motion-blur,640,480,8", "highlight,640,480,8", "highlight-cells,640,480,100",
            "gradient-shadow,640,480,6", "dark-polarity,640,480,6", "real-light,640,480,6", "nominal,1280,720,6", "motion-blur,1280,720,5",
            // 320×240: step 2 first since p16w (a plain scan; glare goes to full resolution).
            "nominal,320,240,8", "highlight,320,240,8", "real-light,320,240,6", "dark-polarity,320,240,6"})
    void windowsHoldEveryPixelTheReadersLookAt(String suite, int w, int h, int count) {
        MarkerDetector garbage = new MarkerDetector(), whole = new MarkerDetector();
        int compared = 0, found = 0;
        for (SceneSpec s : SceneSuites.suite(suite, count, 1616, w, h)) {
            RgbU8 f = SceneRenderer.render(s).image();
            if (garbage.lastGray() == null) { garbage.detect(f); whole.detect(f); }
            GrayU8 g = garbage.lastGray();
            for (int y = 0; y < g.height; y++) for (int x = 0; x < g.width; x++) g.set(x, y, ((x >> 1) + (y >> 1)) % 2 == 0 ? 0 : 255);
            GrayConverter.convert(f, whole.lastGray(), null);
            DetectionResult a = garbage.detect(f), b = whole.detect(f);
            assertThat(a.markers()).as("scene %d of %s: markers with windowed gray", compared, suite).hasSameSizeAs(b.markers());
            for (int i = 0; i < a.markers().size(); i++) {
                MarkerObservation p = a.markers().get(i), q = b.markers().get(i);
                assertThat(p.side()).isEqualTo(q.side());
                assertThat(p.corners()).as("scene %d of %s: corners", compared, suite).isEqualTo(q.corners());
                assertThat(p.quality()).isEqualTo(q.quality());
                assertThat(Arrays.equals(p.bits(), q.bits())).isTrue();
            }
            assertThat(a.rejections()).as("scene %d of %s: rejections", compared, suite).isEqualTo(b.rejections());
            compared++;
            if (b.found()) found++;
        }
        assertThat(found).as("frames with a marker (the comparison must cover readings)").isGreaterThanOrEqualTo(1);
    }
}

package org.autoid.pose.core.vision;

import org.autoid.pose.core.sim.GroundTruth;
import org.autoid.pose.core.sim.ImagePoint;
import org.autoid.pose.core.sim.RenderedScene;
import org.autoid.pose.core.sim.SceneRenderer;
import org.autoid.pose.core.sim.SceneSpec;
import org.autoid.pose.core.sim.SceneSuites;
import org.autoid.pose.core.vision.image.RgbU8;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.TreeMap;

import static org.assertj.core.api.Assertions.assertThat;

/**
 * The tracked frame's fast path on rendered suites: a marker the detector found is followed into the
 * same frame from corners a few pixels off (where it was "last frame"); what the follower accepts must be
 * the marker's own side, with corners as close to the truth as the detector's, and it must refuse a
 * track whose bits or polarity are not the marker's: it never gives a wrong side.
 */
class MarkerFollowerTest {
    /** A side code other than {@code side}'s, as the track of another box would carry (marker.md: 1 bbb 0). */
    private static int[] bitsOf(int side) { return new int[] {1, (side >> 2) & 1, (side >> 1) & 1, side & 1, 0}; }

    private static double maxCornerError(double[] k, GroundTruth t) {
        double worst = 0;
        List<ImagePoint> c = t.corners();
        for (int i = 0; i < 4; i++) worst = Math.max(worst, Math.hypot(k[2 * i] - c.get(i).u(), k[2 * i + 1] - c.get(i).v()));
        return worst;
    }

    @ParameterizedTest(name = "{0} at {1}x{2}")
    @CsvSource({"vga,0,0,0.9", "nominal,640,480,0.9", "strong-tilt,640,480,0.8", "dark-polarity,640,480,0.8", "noisy-jpeg,640,480,0",
            "gradient-shadow,640,480,0.2", "motion-blur,640,480,0", "small-modules,640,480,0", "nominal,1280,720,0.9",
            // At 320×240 the module (≈ 4.4 px) is below the follower's smallest: it refuses them all.
            "nominal,0,0,0", "strong-tilt,0,0,0"})
    void followsTheDetectorsMarkerAndNeverAnotherSide(String suite, int w, int h, double minShare) {
        MarkerDetector detector = new MarkerDetector();
        MarkerFollower follower = new MarkerFollower();
        int seen = 0, followed = 0;
        double worstFollowed = 0, worstDetected = 0, worstCentre = 0;
        Map<String, Integer> why = new TreeMap<>();
        for (SceneSpec spec : SceneSuites.suite(suite, 40, 16, w, h)) {
            RenderedScene scene = SceneRenderer.render(spec);
            if (!scene.hasBox() || !scene.truth().markerInFrame()) continue;
            RgbU8 f = scene.image();
            GroundTruth t = scene.truth();
            DetectionResult d = detector.detect(f);
            MarkerObservation m = d.markers().stream().filter(o -> Math.hypot(o.u() - t.centre().u(), o.v() - t.centre().v()) < 2).findFirst().orElse(null);
            if (m == null || m.side() != t.sideUp()) continue;
            seen++;
            // "Last frame": the same marker a fifth of a module right and up of where it is now (a prediction that far off),
            // followed with no motion predicted.
            double dx = 0.2 * m.modulePx(), dy = -0.15 * m.modulePx();
            MarkerObservation last = moved(m, dx, dy, m.side(), m.bits(), m.polarity());
            MarkerObservation o = follower.follow(f, last, 0, 0, 0, 0, f.width, f.height);
            if (o == null) {
                why.merge(follower.lastFailure().replaceAll("[0-9.]+", "#"), 1, Integer::sum);
            } else {
                followed++;
                assertThat(o.side()).isEqualTo(t.sideUp());
                assertThat(o.bits()).isEqualTo(m.bits());
                worstFollowed = Math.max(worstFollowed, maxCornerError(o.corners(), t));
                worstDetected = Math.max(worstDetected, maxCornerError(m.corners(), t));
                worstCentre = Math.max(worstCentre, Math.hypot(o.u() - m.u(), o.v() - m.v()));
            }
            // Never another side: the track of a box showing another side, or the other polarity, is refused here.
            for (int s = 1; s <= 6; s++) {
                if (s == m.side()) continue;
                assertThat(follower.follow(f, moved(m, dx, dy, s, bitsOf(s), m.polarity()), 0, 0, 0, 0, f.width, f.height))
                        .as("%s: side %d followed as side %d", suite, m.side(), s).isNull();
            }
            Polarity other = m.polarity() == Polarity.LIGHT ? Polarity.DARK : Polarity.LIGHT;
            assertThat(follower.follow(f, moved(m, dx, dy, m.side(), m.bits(), other), 0, 0, 0, 0, f.width, f.height)).isNull();
        }
        System.out.printf(Locale.ROOT, "follower %s %dx%d: %d of %d followed, worst corner %.3f px (detector %.3f), centre to the detector's %.3f; refused: %s%n",
                suite, w, h, followed, seen, worstFollowed, worstDetected, worstCentre, why);
        assertThat(seen).isGreaterThan(10);
        if (minShare == 0 && suite.equals("nominal")) assertThat(followed).isZero();
        assertThat((double) followed / seen).isGreaterThanOrEqualTo(minShare);
        // About as close to the truth as the detector: its worst plus 0.3 px (one pass of two thirds of its profiles, short
        // ones; blurred edges widen the gap most). At these modules (≥ 6 px of 5.6 mm) that is under 0.3 mm.
        if (followed > 0) assertThat(worstFollowed).isLessThan(worstDetected + 0.3);
    }

    private static MarkerObservation moved(MarkerObservation m, double dx, double dy, int side, int[] bits, Polarity p) {
        double[] k = m.corners();
        for (int i = 0; i < 8; i += 2) { k[i] += dx; k[i + 1] += dy; }
        return new MarkerObservation(side, m.u() + dx, m.v() + dy, m.angleImgDeg(), k, m.modulePx(), m.quality(), p, m.threshold(), bits, m.edgeRmsPx());
    }
}

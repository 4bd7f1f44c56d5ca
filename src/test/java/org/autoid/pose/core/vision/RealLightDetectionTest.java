package org.autoid.pose.core.vision;

import org.autoid.pose.adapter.image.RenderedScenes;
import org.autoid.pose.core.geometry.ExactCamera;
import org.autoid.pose.core.geometry.PoseSolver;
import org.autoid.pose.core.pose.FramePose;
import org.autoid.pose.core.pose.FrameStatus;
import org.autoid.pose.core.pose.PoseFinder;
import org.autoid.pose.core.sim.RenderedScene;
import org.autoid.pose.core.sim.SceneSpec;
import org.autoid.pose.core.sim.SceneSuites;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

/**
 * Real light (issue 12, n12r): the {@code real-light} combination — gradient, vignetting, a
 * highlight beside the marker, a second marked box, noise, JPEG 80, a hand off the marker — and
 * {@code gradient-shadow}, as {@code pose accuracy} draws them (seed 2002, JPEG from the image
 * adapter), through the detector and the pose finder with the PML module check. The scenes listed
 * are those the detector of main 8308184 did not read; each must now be read with its true side
 * (docs/accuracy.md, "Real light: three edges, halos, proposals").
 */
class RealLightDetectionTest {

    /**
     * At 320×240: highlights whose halo pulled one edge of the rectangle (cells read a module off,
     * a frame band end under the halo), single clipped pixels from noise on an overexposed print
     * taken for glare, a soft halo without clipping, the marker's own collection inside a merged one.
     * At 640×480 also the marker's rectangle that came fifth of the second path's proposals behind
     * its cell pairs.
     */
    @ParameterizedTest(name = "{0} {1}x{2}")
    @CsvSource({
            "real-light,320,240,'54 74 94 98 105 120 127 130 160 170 188 222 232 245 296 297 299 300 338 345 383 396 420 468 476 483 488'",
            "real-light,640,480,'5 15 21 39 43 59 82 84 93 94 98 105 115 118 120 125 132 134 167 176 178 179 184 188 192 201 204 215'",
            "gradient-shadow,320,240,'483'"})
    void scenesMissedBeforeAreReadWithTheirTrueSide(String suite, int w, int h, String scenes) {
        // 320×240 is the suites' own size: drawn as `pose accuracy` draws them without --size.
        List<SceneSpec> specs = w == 320 && h == 240 ? SceneSuites.suite(suite, 500, 2002) : SceneSuites.suite(suite, 500, 2002, w, h);
        PoseFinder finder = new PoseFinder(new PoseSolver(new ExactCamera(specs.get(0).camera()), PoseSolver.DEFAULT_MODULE_TOLERANCE));
        MarkerDetector det = new MarkerDetector();
        List<String> missed = new ArrayList<>(), wrong = new ArrayList<>();
        String[] list = scenes.split(" ");
        for (String n : list) {
            SceneSpec s = specs.get(Integer.parseInt(n));
            RenderedScene scene = RenderedScenes.renderWithJpeg(s);
            FramePose fp = finder.find(det.detect(scene.image()), s.box());
            if (fp.status() != FrameStatus.OK) missed.add("#" + n + " " + fp.status().word + ": " + fp.message());
            else if (fp.estimate().pose().sideUp().number != scene.truth().sideUp())
                wrong.add("#" + n + " read side " + fp.estimate().pose().sideUp().number + ", truth " + scene.truth().sideUp());
        }
        System.out.printf(Locale.ROOT, "[%s %dx%d, scenes main missed] %d of %d read, %d wrong sides%n",
                suite, w, h, list.length - missed.size() - wrong.size(), list.length, wrong.size());
        assertThat(wrong).as("wrong sides").isEmpty();
        assertThat(missed).as("scenes not read").isEmpty();
    }

    /**
     * Issue 12 (p12): scenes main 4832412 did not read. gradient-shadow: a shadow band's edge across a
     * marker whose lit part is overexposed to 255 (gradient up to 1.5×), the shaded references below
     * clipping — the glare guards took the clipped light cells for a lamp (ShadowStep in the dark
     * print tells the shadow apart); read before the glare work (1287f7f), all of them.
     * real-light at 640×480: a highlight that reaches the frame's border, carrying the marker's
     * collection with it (border-touching collections were never examined or proposed).
     */
    @ParameterizedTest(name = "{0} {1}x{2}")
    @CsvSource({
            "gradient-shadow,320,240,'88 147 150 247'",
            "gradient-shadow,640,480,'110 198 210 386 458 483'",
            "real-light,640,480,'87 126 349'"})
    void shadowEdgesOnOverexposedPrintAndGlareAtTheBorderAreRead(String suite, int w, int h, String scenes) {
        scenesMissedBeforeAreReadWithTheirTrueSide(suite, w, h, scenes);
    }

    /**
     * Scenes where a rectangle guessed from three edges once read a wrong side on this branch: a soft
     * halo's guess through a shadow edge across a cell (gradient-shadow, seed 2002, 640×480; now
     * refused by the margin rule) and a clipped highlight at the start end that bent both long edges
     * (real-light, seed 7, 320×240; now refused by the parallel-edges rule). Read right or not at all.
     */
    @ParameterizedTest(name = "{0} seed {1} {2}x{3} #{4}")
    @CsvSource({"gradient-shadow,2002,640,480,493", "real-light,7,320,240,230"})
    void guessedRectanglesNeverReadAWrongSide(String suite, long seed, int w, int h, int n) {
        List<SceneSpec> specs = w == 320 && h == 240 ? SceneSuites.suite(suite, n + 1, seed) : SceneSuites.suite(suite, n + 1, seed, w, h);
        SceneSpec s = specs.get(n);
        RenderedScene scene = RenderedScenes.renderWithJpeg(s);
        FramePose fp = new PoseFinder(new PoseSolver(new ExactCamera(s.camera()), PoseSolver.DEFAULT_MODULE_TOLERANCE)).find(new MarkerDetector().detect(scene.image()), s.box());
        if (fp.status() == FrameStatus.OK) assertThat(fp.estimate().pose().sideUp().number).as("side read").isEqualTo(scene.truth().sideUp());
    }

    /**
     * Issue 12 (q12): scenes main 3cb5156 did not read because the first search read the second box's
     * marker (7 mm module, refused by the PML check) and returned with it: this box's marker was merged
     * with a soft halo (no light at clipping, so no glare paths) and the light table into one collection
     * too large to be a candidate at the global threshold, or, at 640×480, not isolated at the coarse
     * level. Read through the batch path: where no marker found is the box's, the pose finder asks for
     * the detector's thorough search.
     */
    @ParameterizedTest(name = "{0} seed {1} {2}x{3}")
    @CsvSource({
            "real-light,2002,320,240,'1 62 374 440'",
            "real-light,7,320,240,'62 108 247 298 345 364 398 469 494'",
            "real-light,2002,640,480,'1 198 355 374 440'",
            "real-light,7,640,480,'62 108 268 285 319 398 469'"})
    void aSecondBoxsMarkerReadFirstNoLongerHidesThisBoxs(String suite, long seed, int w, int h, String scenes) {
        String[] list = scenes.split(" ");
        int last = 0;
        for (String n : list) last = Math.max(last, Integer.parseInt(n));
        List<SceneSpec> specs = w == 320 && h == 240 ? SceneSuites.suite(suite, last + 1, seed) : SceneSuites.suite(suite, last + 1, seed, w, h);
        PoseFinder finder = new PoseFinder(new PoseSolver(new ExactCamera(specs.get(0).camera()), PoseSolver.DEFAULT_MODULE_TOLERANCE));
        MarkerDetector det = new MarkerDetector();
        List<String> missed = new ArrayList<>(), wrong = new ArrayList<>();
        for (String n : list) {
            SceneSpec s = specs.get(Integer.parseInt(n));
            RenderedScene scene = RenderedScenes.renderWithJpeg(s);
            FramePose fp = finder.find(det, scene.image(), s.box()).pose();
            if (fp.status() != FrameStatus.OK) missed.add("#" + n + " " + fp.status().word + ": " + fp.message());
            else if (fp.estimate().pose().sideUp().number != scene.truth().sideUp())
                wrong.add("#" + n + " read side " + fp.estimate().pose().sideUp().number + ", truth " + scene.truth().sideUp());
        }
        System.out.printf(Locale.ROOT, "[%s seed %d %dx%d, a second box read first on main] %d of %d read, %d wrong sides%n",
                suite, seed, w, h, list.length - missed.size() - wrong.size(), list.length, wrong.size());
        assertThat(wrong).as("wrong sides").isEmpty();
        assertThat(missed).as("scenes not read").isEmpty();
    }

    /**
     * The detector's thorough search, on its own: beside the second box's marker (which the first search reads and
     * returns with) it finds this box's marker, with its true side, at its true centre. At 320×240 a soft halo had
     * merged it with the table at the global threshold; at 640×480 the coarse level read the second box's marker and stopped.
     */
    @ParameterizedTest(name = "seed {0} {1}x{2} #{3}")
    @CsvSource({"7,320,240,62", "7,320,240,108", "2002,640,480,198", "7,640,480,108"})
    void theThoroughSearchFindsTheMarkerBesideASecondBoxs(long seed, int w, int h, int n) {
        List<SceneSpec> specs = w == 320 && h == 240 ? SceneSuites.suite(SceneSuites.REAL_LIGHT, n + 1, seed)
                : SceneSuites.suite(SceneSuites.REAL_LIGHT, n + 1, seed, w, h);
        RenderedScene scene = RenderedScenes.renderWithJpeg(specs.get(n));
        var truth = scene.truth();
        DetectionResult d = new MarkerDetector().detectThoroughly(scene.image());
        List<String> seen = new ArrayList<>();
        boolean box = false;
        for (MarkerObservation m : d.markers()) {
            seen.add(String.format(Locale.ROOT, "side %d at %.1f,%.1f", m.side(), m.u(), m.v()));
            if (m.side() == truth.sideUp() && Math.hypot(m.u() - truth.centreU(), m.v() - truth.centreV()) < truth.modulePx()) box = true;
        }
        assertThat(box).as("side %d at %.1f,%.1f among %s", truth.sideUp(), truth.centreU(), truth.centreV(), seen).isTrue();
    }

    /**
     * The thorough search costs only where the first one saw markers and none is the box's: a clean frame whose marker the
     * first search reads, and an empty table (where the first search found nothing and ran every fallback already), never run it.
     */
    @Test
    void cleanFramesAndEmptyTablesNeverRunTheThoroughSearch() {
        MarkerDetector det = new MarkerDetector();
        for (String suite : List.of(SceneSuites.NOMINAL, SceneSuites.EMPTY_TABLE))
            for (SceneSpec s : SceneSuites.suite(suite, 40, 2002)) {
                RenderedScene scene = RenderedScenes.renderWithJpeg(s);
                PoseFinder.Search found = new PoseFinder(new PoseSolver(new ExactCamera(s.camera()), PoseSolver.DEFAULT_MODULE_TOLERANCE))
                        .find(det, scene.image(), s.box());
                assertThat(found.thorough()).as("%s: %s", suite, found.pose().message()).isFalse();
                assertThat(found.pose().status()).as(suite).isEqualTo(scene.truth() == null ? FrameStatus.NO_MARKER : FrameStatus.OK);
            }
    }

    /**
     * Issue 12 (q12): out-of-sample wrong sides of main 3cb5156 (seed 13, 640×480): a highlight at a corner pulled one
     * corner of the refined rectangle out by most of a module (short edges 56–66 % apart), the aspect stayed within
     * the check, and the cells read through it gave side 5 for 2 ({@code highlight} #431) and 6 for 4
     * ({@code real-light} #402). Such a quad is no rectangle's image: refused, and the marker is read from its other
     * rectangles (three edges, full resolution) with its true side.
     */
    @ParameterizedTest(name = "{0} seed {1} {2}x{3} #{4}")
    @CsvSource({"highlight,13,640,480,431", "real-light,13,640,480,402"})
    void aCornerPulledByAHaloNoLongerReadsAWrongSide(String suite, long seed, int w, int h, int n) {
        SceneSpec s = SceneSuites.suite(suite, n + 1, seed, w, h).get(n);
        RenderedScene scene = RenderedScenes.renderWithJpeg(s);
        FramePose fp = new PoseFinder(new PoseSolver(new ExactCamera(s.camera()), PoseSolver.DEFAULT_MODULE_TOLERANCE))
                .find(new MarkerDetector(), scene.image(), s.box()).pose();
        assertThat(fp.status()).as(fp.message()).isEqualTo(FrameStatus.OK);
        assertThat(fp.estimate().pose().sideUp().number).as("side read").isEqualTo(scene.truth().sideUp());
    }

    /** Out of sample (seed 7): the combination read ≥ 146 of 150 (main 8308184: 143, this branch 148), never a wrong side. */
    @Test
    void theCombinationIsReadOutOfSample() {
        List<SceneSpec> specs = SceneSuites.suite(SceneSuites.REAL_LIGHT, 150, 7);
        PoseFinder finder = new PoseFinder(new PoseSolver(new ExactCamera(specs.get(0).camera()), PoseSolver.DEFAULT_MODULE_TOLERANCE));
        MarkerDetector det = new MarkerDetector();
        int read = 0, wrong = 0;
        for (SceneSpec s : specs) {
            RenderedScene scene = RenderedScenes.renderWithJpeg(s);
            FramePose fp = finder.find(det.detect(scene.image()), s.box());
            if (fp.status() != FrameStatus.OK) continue;
            if (fp.estimate().pose().sideUp().number == scene.truth().sideUp()) read++;
            else wrong++;
        }
        System.out.printf(Locale.ROOT, "[real-light seed 7, 320x240] %d of %d read, %d wrong sides%n", read, specs.size(), wrong);
        assertThat(wrong).as("wrong sides").isZero();
        assertThat(read).as("read of %d", specs.size()).isGreaterThanOrEqualTo(146);
    }

    /** The rectangle from three edges puts a pulled edge back where 7:3 of its opposite puts it, for each of the four. */
    @Test
    void aPulledEdgeIsPutBackFromTheOtherThree() {
        // A 7:3 rectangle turned by 30° (MarkerCorners order), 5 px modules.
        double c = Math.cos(Math.toRadians(30)), s = Math.sin(Math.toRadians(30)), m = 5;
        double[] k = new double[8];
        for (int i = 0; i < 4; i++) {
            double x = MarkerCorners.OUTER[2 * i] * m, y = MarkerCorners.OUTER[2 * i + 1] * m;
            k[2 * i] = 100 + c * x - s * y;
            k[2 * i + 1] = 80 + s * x + c * y;
        }
        int[][] moved = {{0, 1}, {1, 2}, {3, 2}, {0, 3}};
        for (int e = 0; e < 4; e++) {
            double[] pulled = k.clone();
            // Pull edge e outward by 4 px (a halo beyond it) along the edges beside it.
            for (int corner : moved[e]) {
                int from = e == 0 ? (corner == 0 ? 3 : 2) : e == 2 ? (corner == 3 ? 0 : 1) : e == 1 ? (corner == 1 ? 0 : 3) : (corner == 0 ? 1 : 2);
                double dx = k[2 * corner] - k[2 * from], dy = k[2 * corner + 1] - k[2 * from + 1], n = Math.hypot(dx, dy);
                pulled[2 * corner] += 4 * dx / n;
                pulled[2 * corner + 1] += 4 * dy / n;
            }
            double[] back = ThreeEdges.rebuilt(pulled, e, new double[8]);
            for (int i = 0; i < 8; i++) assertThat(back[i]).as("edge %d, coordinate %d", e, i).isCloseTo(k[i], within(1e-9));
        }
    }
}

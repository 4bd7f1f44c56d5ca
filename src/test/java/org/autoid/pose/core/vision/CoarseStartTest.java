package org.autoid.pose.core.vision;

import org.autoid.pose.core.sim.GroundTruth;
import org.autoid.pose.core.sim.ImagePoint;
import org.autoid.pose.core.sim.RenderedScene;
import org.autoid.pose.core.sim.SceneRenderer;
import org.autoid.pose.core.sim.SceneSpec;
import org.autoid.pose.core.sim.SceneSuites;
import org.autoid.pose.core.vision.image.GrayU8;
import org.autoid.pose.core.vision.image.RgbU8;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

import java.util.List;
import java.util.Locale;

import static org.assertj.core.api.Assertions.assertThat;

/**
 * The first levels below 1280 px (issue 16, p16w): step 4 at 640×480, step 2 at 320×240. Their bar is two
 * coarse pixels a module; the edge fit from it must land where the fit from a full-resolution bar lands, and a
 * level that cannot run the glare paths must hand the frame on when light at clipping lies next to its
 * candidate, even where its samples missed it.
 */
class CoarseStartTest {
    /** The worst distance of a fitted corner to the nearest true one (the fit's corners are in the bar's frame, not the side's). */
    private static double cornerError(double[] k, GroundTruth t) {
        double worst = 0;
        List<ImagePoint> c = t.corners();
        for (int i = 0; i < 4; i++) {
            double near = Double.MAX_VALUE;
            for (ImagePoint p : c) near = Math.min(near, Math.hypot(k[2 * i] - p.u(), k[2 * i + 1] - p.v()));
            worst = Math.max(worst, near);
        }
        return worst;
    }

    @Test
    void theFirstLevelsAreStepFourAtVgaAndStepTwoAtQvga() {
        assertThat(MarkerDetector.firstCoarseStep(640, 480)).isEqualTo(4);
        assertThat(MarkerDetector.firstCoarseStep(320, 240)).isEqualTo(2);
        assertThat(MarkerDetector.firstCoarseStep(1280, 720)).isEqualTo(6);
        assertThat(MarkerDetector.firstCoarseStep(160, 120)).isZero();
    }

    /**
     * A bar off by what a coarse level's may be (a third of a coarse pixel, 1.5°, 4 % in length and width): the fit
     * laid out from its own first pass is as close to the truth as the fit from the full-resolution bar.
     */
    @ParameterizedTest(name = "{0}x{1}")
    @CsvSource({"640,480,4", "320,240,2"})
    void theFitFromACoarseBarLandsWhereTheFullResolutionFitLands(int w, int h, int step) {
        EdgeRefiner refiner = new EdgeRefiner();
        CollectionLabeler labeler = new CollectionLabeler();
        PixelCollections pcs = new PixelCollections();
        HoleFiller filler = new HoleFiller();
        int[] hist = new int[256];
        double[] work = new double[ThresholdSelector.WORK];
        double sumFine = 0, sumCoarse = 0, sumPlain = 0, worstFine = 0, worstCoarse = 0;
        int n = 0;
        for (SceneSpec spec : SceneSuites.suite(SceneSuites.NOMINAL, 40, 1616, w, h)) {
            RenderedScene scene = SceneRenderer.render(spec);
            if (!scene.hasBox() || !scene.truth().markerInFrame()) continue;
            GroundTruth t = scene.truth();
            RgbU8 f = scene.image();
            GrayU8 g = new GrayU8(w, h);
            GrayConverter.convert(f, g, hist);
            int threshold = ThresholdSelector.select(hist, work).value();
            labeler.label(g, true, threshold, null, pcs);
            int marker = -1;
            double best = 3;
            for (int c = 0; c < pcs.count(); c++) {
                if (pcs.area(c) < 50) continue;
                double d = Math.hypot(pcs.centroidX(c) - t.centre().u(), pcs.centroidY(c) - t.centre().v());
                if (d < best) { best = d; marker = c; }
            }
            if (marker < 0) continue;
            FilledBar bar = filler.fill(pcs, marker);
            EdgeRefiner.Result fine = refiner.refine(g, bar, true);
            double off = 0.35 * step;
            FilledBar rough = new FilledBar(bar.area(), bar.holes(), bar.cx() + off, bar.cy() - off, bar.theta() + Math.toRadians(1.5),
                    bar.length() * 1.04, bar.width() * 0.96);
            EdgeRefiner.Result coarse = refiner.refineFromCoarse(g, rough, true, false), plain = refiner.refine(g, rough, true);
            double ep = cornerError(plain.corners(), t);
            sumPlain += ep * ep;
            assertThat(fine).isNotNull();
            assertThat(coarse).as("fit from the rough bar").isNotNull();
            double ef = cornerError(fine.corners(), t), ec = cornerError(coarse.corners(), t);
            sumFine += ef * ef; sumCoarse += ec * ec;
            worstFine = Math.max(worstFine, ef); worstCoarse = Math.max(worstCoarse, ec);
            n++;
        }
        double rmsFine = Math.sqrt(sumFine / n), rmsCoarse = Math.sqrt(sumCoarse / n), rmsPlain = Math.sqrt(sumPlain / n);
        System.out.printf(Locale.ROOT, "coarse start %dx%d, %d markers: worst corner error %.3f px from the full-resolution bar, %.3f from a rough one (rms %.3f / %.3f; %.3f without the new layout)%n",
                w, h, n, worstFine, worstCoarse, rmsFine, rmsCoarse, rmsPlain);
        assertThat(n).isGreaterThan(25);
        assertThat(rmsCoarse).isLessThan(rmsFine * 1.1 + 0.005);
        assertThat(worstCoarse).isLessThan(worstFine + 0.05);
    }

    /**
     * One pixel (320×240) or a 3×3 spot (640×480) at 255 just outside the marker, between the first level's
     * samples: that level's histogram is clean, its candidate's window is not, and the frame goes to the next level
     * (which runs the glare rules as before). The same frame without the spot is read at the first level.
     */
    @ParameterizedTest(name = "{0}x{1}")
    @CsvSource({"640,480,4,3", "320,240,2,1"})
    void aFirstLevelHandsOnLightAtClippingItsSamplesMissed(int w, int h, int step, int spot) {
        int handedOn = 0, read = 0;
        for (SceneSpec spec : SceneSuites.suite(SceneSuites.NOMINAL, 12, 1617, w, h)) {
            RenderedScene scene = SceneRenderer.render(spec);
            if (!scene.hasBox() || !scene.truth().markerInFrame()) continue;
            GroundTruth t = scene.truth();
            MarkerDetector detector = new MarkerDetector();
            DetectionResult clean = detector.detect(scene.image());
            if (!clean.found() || detector.lastLevelStep() != step) continue;
            read++;
            // Half a module beyond corner 0, on the diagonal: inside the window, outside the marker and its edge profiles' reach.
            ImagePoint c0 = t.corners().get(0);
            double dx = c0.u() - t.centre().u(), dy = c0.v() - t.centre().v(), d = Math.hypot(dx, dy), out = 1.2 * t.modulePx();
            int x = (int) (c0.u() + dx / d * out), y = (int) (c0.v() + dy / d * out);
            // Off every sample of the level: coordinates 1 .. step-1 modulo the step.
            x = x - Math.floorMod(x, step) + 1; y = y - Math.floorMod(y, step) + 1;
            RgbU8 f = scene.image();
            for (int j = 0; j < spot; j++) for (int i = 0; i < spot; i++)
                for (int ch = 0; ch < 3; ch++) f.data[f.offset + (y + j) * f.stride + 3 * (x + i) + ch] = (byte) 255;
            DetectionResult lit = detector.detect(f);
            assertThat(detector.lastLevelStep()).as("scene with a spot at (%d, %d): the level that read it", x, y).isLessThan(step);
            assertThat(lit.found()).isTrue();
            assertThat(lit.markers().get(0).side()).isEqualTo(t.sideUp());
            handedOn++;
        }
        assertThat(read).as("clean frames read at the first level").isGreaterThan(6);
        assertThat(handedOn).isEqualTo(read);
    }
}

package org.autoid.pose.core.vision;

import org.autoid.pose.core.geometry.CameraParams;
import org.autoid.pose.core.geometry.ExactCamera;
import org.autoid.pose.core.geometry.PoseSolver;
import org.autoid.pose.core.geometry.Side;
import org.autoid.pose.core.pose.FramePose;
import org.autoid.pose.core.pose.FrameStatus;
import org.autoid.pose.core.pose.PoseFinder;
import org.autoid.pose.core.sim.GroundTruth;
import org.autoid.pose.core.sim.RealLight;
import org.autoid.pose.core.sim.RenderedScene;
import org.autoid.pose.core.sim.SceneRenderer;
import org.autoid.pose.core.sim.SceneSpec;
import org.autoid.pose.core.sim.SceneSuites;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.SplittableRandom;

import static org.assertj.core.api.Assertions.assertThat;

/**
 * Markers under a specular highlight (issue 12): a lamp's glare on a glossy carton beside the marker
 * — beyond one end, beyond a long edge, off a corner — touching the frame but never over the cells,
 * peak up to full saturation. Before the second candidate path the detector lost most of these (the
 * highlight joined the light frame into one collection that was no rectangle).
 */
class HighlightDetectionTest {

    @ParameterizedTest(name = "{0} {1}x{2}")
    @CsvSource({"END,320,240", "LONG_EDGE,320,240", "CORNER,320,240", "END,640,480", "LONG_EDGE,640,480", "CORNER,640,480"})
    void everySideAndPolarityIsReadWithAHighlightBesideTheMarker(RealLight.Beside where, int w, int h) {
        CameraParams cam = CameraParams.paperRig().withSize(w, h);
        SplittableRandom rng = new SplittableRandom(where.ordinal() * 7919L + w);
        MarkerDetector det = new MarkerDetector();
        List<String> misses = new ArrayList<>();
        int frames = 0, wrong = 0;
        double worstPx = 0;
        for (Polarity polarity : new Polarity[] {Polarity.LIGHT, Polarity.DARK})
            for (Side side : Side.values())
                for (int k = 0; k < 2; k++) {
                    double yaw = rng.nextDouble(0, 360);
                    double[] xy = SceneSuites.placeMarkerInFrame(cam, SceneSuites.paperBox(), side, yaw, rng);
                    SceneSpec spec = SceneSpec.builder().camera(cam).box(SceneSuites.paperBox()).resting(side, xy[0], xy[1], yaw)
                            .polarity(polarity).noiseSigma(2).blurSigma(w >= 640 ? 0.8 : 0.5).seed(rng.nextLong()).build();
                    spec = spec.toBuilder().highlight(RealLight.besideMarker(spec, where, rng)).build();
                    RenderedScene scene = SceneRenderer.render(spec);
                    GroundTruth gt = scene.truth();
                    DetectionResult r = det.detect(scene.image());
                    frames++;
                    MarkerObservation m = RenderedDetectionTest.nearest(r, gt);
                    if (m == null) { misses.add(polarity + " side " + side.number + " yaw " + (int) yaw + ": " + r.rejections()); continue; }
                    if (m.side() != side.number) wrong++;
                    worstPx = Math.max(worstPx, Math.hypot(m.u() - gt.centreU(), m.v() - gt.centreV()));
                }
        System.out.printf(Locale.ROOT, "[highlight %s %dx%d] %d of %d read, %d wrong sides, worst centre error %.3f px%n",
                where, w, h, frames - misses.size(), frames, wrong, worstPx);
        // Before the second path and the glare guards about 60 % were read (docs/accuracy.md).
        assertThat(wrong).as("wrong sides").isZero();
        assertThat(misses.size()).as("markers not read: %s", misses).isLessThanOrEqualTo(2);
        assertThat(worstPx).as("worst centre error, px").isLessThan(1.5);
    }

    /**
     * A highlight over the cells: what is read is right, and a marker that cannot be read is a
     * no-marker whose message says the marker was seen but its cells were unreadable.
     */
    @Test
    void aHighlightOverTheCellsNeverReadsAWrongSideAndSaysWhy() {
        PoseFinder finder = new PoseFinder(new PoseSolver(new ExactCamera(CameraParams.paperRig()), 0.12));
        MarkerDetector det = new MarkerDetector();
        int read = 0, wrong = 0, unreadable = 0;
        List<String> unclear = new ArrayList<>();
        List<SceneSpec> specs = SceneSuites.suite(SceneSuites.HIGHLIGHT_CELLS, 120, 21);
        for (SceneSpec s : specs) {
            RenderedScene scene = SceneRenderer.render(s);
            FramePose fp = finder.find(det.detect(scene.image()), s.box());
            if (fp.status() == FrameStatus.OK) {
                read++;
                if (fp.estimate().pose().sideUp().number != scene.truth().sideUp()) wrong++;
            } else if (fp.status() == FrameStatus.NO_MARKER && fp.message().contains("marker seen") && fp.message().contains("cells unreadable")) unreadable++;
            else unclear.add(fp.status().word + ": " + fp.message());
        }
        System.out.printf(Locale.ROOT, "[highlight over cells] %d read, %d wrong, %d said cells unreadable, %d other%n", read, wrong, unreadable, unclear.size());
        // Before: 11 of 200 read a wrong side, and no miss said why.
        assertThat(wrong).as("wrong sides").isZero();
        assertThat(unclear.size()).as("misses that do not say the cells were unreadable: %s", unclear).isLessThanOrEqualTo(specs.size() / 40);
        assertThat(read + unreadable + unclear.size()).isEqualTo(specs.size());
    }

    /**
     * The {@code highlight-cells} scenes (seed 2002, as {@code pose accuracy} draws them) that read a
     * wrong side before the light ceiling: a lamp's spot clips a dark cell and the frame band beside
     * it (both polarities), a large soft spot lifts a dark cell to a faint light reading between two
     * clipped bands, a spot's flank reaches a dark cell. Each must now be read right or be a no-marker
     * that says the marker was seen but its cells were unreadable. Clipped white paper, which reads
     * 255 everywhere, is covered by MarkerSheetTest's rendered PDF sheets.
     */
    @ParameterizedTest(name = "{0}x{1} scenes {2}")
    @CsvSource({"320,240,'39 95 100 135 193 263 405 438 440'", "640,480,'95 100 135 193 263 291 401 440'"})
    void theSpotsThatReadWrongSidesAreNowUnreadable(int w, int h, String scenes) {
        List<SceneSpec> specs = SceneSuites.suite(SceneSuites.HIGHLIGHT_CELLS, 500, 2002, w, h);
        PoseFinder finder = new PoseFinder(new PoseSolver(new ExactCamera(specs.get(0).camera()), 0.12));
        MarkerDetector det = new MarkerDetector();
        List<String> wrong = new ArrayList<>(), unclear = new ArrayList<>();
        int unreadable = 0;
        for (String n : scenes.split(" ")) {
            SceneSpec s = specs.get(Integer.parseInt(n));
            RenderedScene scene = SceneRenderer.render(s);
            FramePose fp = finder.find(det.detect(scene.image()), s.box());
            if (fp.status() == FrameStatus.OK) {
                if (fp.estimate().pose().sideUp().number != scene.truth().sideUp())
                    wrong.add("#" + n + " read side " + fp.estimate().pose().sideUp().number + ", truth " + scene.truth().sideUp());
            } else if (fp.status() == FrameStatus.NO_MARKER && fp.message().contains("marker seen") && fp.message().contains("cells unreadable")) unreadable++;
            else unclear.add("#" + n + " " + fp.status().word + ": " + fp.message());
        }
        System.out.printf(Locale.ROOT, "[spots that read wrong sides %dx%d] %d said cells unreadable, %d wrong, %d other%n", w, h, unreadable, wrong.size(), unclear.size());
        assertThat(wrong).as("wrong sides").isEmpty();
        assertThat(unclear).as("misses that do not say the cells were unreadable").isEmpty();
    }

    /** The clip test asks about pixels outside the image too (a frame band end beyond the border): no pixel there, no clip, no exception. */
    @Test
    void theClipTestOutsideTheImageIsFalse() {
        org.autoid.pose.core.vision.image.GrayU8 g = new org.autoid.pose.core.vision.image.GrayU8(8, 8);
        java.util.Arrays.fill(g.data, (byte) 255);
        assertThat(Bilinear.clipped(g, 4, 4, true, true)).isTrue();
        assertThat(Bilinear.clipped(g, -3, -2.5, true, true)).isFalse();
        assertThat(Bilinear.clipped(g, 4, 40, true, true)).isFalse();
        assertThat(Bilinear.sampleFlagged(g, 4, 4)).isGreaterThanOrEqualTo(Bilinear.CLIPPED);
    }

    /** Empty tables with clutter, vignetting and a highlight anywhere: a highlight never becomes a marker. */
    @Test
    void highlightsOnEmptyTablesGiveNoDetection() {
        MarkerDetector det = new MarkerDetector();
        int fp = 0;
        for (int[] size : new int[][] {{320, 240}, {640, 480}}) {
            List<SceneSpec> specs = SceneSuites.suite(SceneSuites.EMPTY_HIGHLIGHT, 60, 31, size[0], size[1]);
            for (SceneSpec s : specs) if (det.detect(SceneRenderer.render(s).image()).found()) fp++;
        }
        System.out.printf(Locale.ROOT, "[false positives] %d of 120 empty tables with highlights%n", fp);
        assertThat(fp).isZero();
    }
}

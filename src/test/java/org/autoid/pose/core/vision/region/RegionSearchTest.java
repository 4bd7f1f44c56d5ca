package org.autoid.pose.core.vision.region;

import org.autoid.pose.core.geometry.CameraParams;
import org.autoid.pose.core.geometry.Side;
import org.autoid.pose.core.sim.SceneRenderer;
import org.autoid.pose.core.sim.SceneSpec;
import org.autoid.pose.core.sim.SceneSuites;
import org.autoid.pose.core.vision.DetectionResult;
import org.autoid.pose.core.vision.DetectorConfig;
import org.autoid.pose.core.vision.MarkerDetector;
import org.autoid.pose.core.vision.MarkerObservation;
import org.autoid.pose.core.vision.image.RgbU8;
import org.junit.jupiter.api.Test;

import java.util.ArrayList;
import java.util.List;
import java.util.SplittableRandom;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

/** The live search around the last markers: same markers as the whole-frame search, whole frame on schedule and when lost. */
class RegionSearchTest {
    private static final CameraParams CAM = CameraParams.paperRig().withSize(640, 480);

    /** A box sliding 3 mm a frame across the table, 12 frames. */
    private static List<RgbU8> sliding(Side side, double yaw) { return sliding(side, yaw, 0); }

    private static List<RgbU8> sliding(Side side, double yaw, double dy) {
        SplittableRandom rng = new SplittableRandom(16);
        double[] xy = SceneSuites.placeMarkerInFrame(CAM, SceneSuites.paperBox(), side, yaw, rng);
        List<RgbU8> out = new ArrayList<>();
        for (int i = 0; i < 12; i++)
            out.add(SceneRenderer.render(SceneSpec.builder().camera(CAM).box(SceneSuites.paperBox()).resting(side, xy[0] + 0.003 * i, xy[1] + dy, yaw)
                    .noiseSigma(2).blurSigma(0.5).seed(i + 1).build()).image());
        return out;
    }

    /**
     * A whole frame finds every marker in view, not only the first level's: a coarse first level (step 4 at
     * 640×480, step 2 at 320×240) returns once it has found a marker, and a box of a smaller class beside a larger
     * one went unseen for seconds in the station (`station --bench --boxes 4 --size 640x480`: 268 and 305 frames).
     */
    @org.junit.jupiter.params.ParameterizedTest(name = "{0}x{1}")
    @org.junit.jupiter.params.provider.CsvSource({"640, 480", "320, 240"})
    void aWholeFrameFindsASmallerClassesMarkerBesideALargerOne(int w, int h) {
        CameraParams cam = CameraParams.paperRig().withSize(w, h);
        var big = SceneSuites.paperBox();
        var small = org.autoid.pose.core.sim.TableScript.SMALL_BOX;
        RgbU8 frame = SceneRenderer.renderSeveral(SceneSpec.builder().camera(cam).box(big).boxVisible(false).noiseSigma(2).blurSigma(0.5)
                .seed(3).build(), List.of(
                new SceneRenderer.Placed(big, org.autoid.pose.core.geometry.Pose.resting(big, Side.TOP, -0.035, 0.0, 20)),
                new SceneRenderer.Placed(small, org.autoid.pose.core.geometry.Pose.resting(small, Side.TOP, 0.055, 0.01, 110))), List.of());
        DetectionResult r = new RegionSearch(DetectorConfig.defaults(), 15).detect(frame);
        assertThat(r.markers()).as("markers found in the whole frame: %s", r.markers()).hasSize(2);
    }

    @Test
    void regionsFindWhatTheWholeFrameFindsAndTheWholeFrameComesOnSchedule() {
        List<RgbU8> frames = sliding(Side.values()[2], 35);
        // The region's own search (the follower's agreement with it: trackedFramesFollowTheMarkerAndAgreeWithTheFullSearch).
        RegionSearch search = new RegionSearch(DetectorConfig.defaults(), 5).following(false);
        MarkerDetector whole = new MarkerDetector();
        List<Boolean> regions = new ArrayList<>();
        for (RgbU8 f : frames) {
            DetectionResult r = search.detect(f), w = whole.detect(f);
            regions.add(search.lastWasRegions());
            assertThat(r.found()).isTrue();
            assertThat(w.found()).isTrue();
            MarkerObservation a = r.markers().get(0), b = w.markers().get(0);
            assertThat(a.side()).isEqualTo(b.side());
            // Same full-resolution pixels; the whole frame starts the edge fit from the half-resolution bar, a region from
            // the full-resolution one, so the profiles sit a little apart: centres agree to 0.05 px, corners (extrapolated) to 0.25.
            assertThat(a.u()).isCloseTo(b.u(), within(0.05));
            assertThat(a.v()).isCloseTo(b.v(), within(0.05));
            double[] ka = a.corners(), kb = b.corners();
            for (int i = 0; i < 8; i++) assertThat(ka[i]).isCloseTo(kb[i], within(0.25));
        }
        // Whole frame at 0, 5, 10; regions in between.
        assertThat(regions).containsExactly(false, true, true, true, true, false, true, true, true, true, false, true);
    }

    @Test
    void trackedFramesFollowTheMarkerAndAgreeWithTheFullSearch() {
        // Issue 16: on tracked frames the marker is followed from its last corners (MarkerFollower), not searched for.
        // Against the renderer's truth the followed marker is as good as the full search's, to a tenth of a pixel
        // (one pass of profiles instead of two; at this module 0.06 mm).
        for (double yaw : new double[] {0, 35, 100, 250}) {
            Side side = Side.values()[(int) (yaw / 50) % 6];
            SplittableRandom rng = new SplittableRandom(16);
            double[] xy = SceneSuites.placeMarkerInFrame(CAM, SceneSuites.paperBox(), side, yaw, rng);
            RegionSearch search = new RegionSearch(DetectorConfig.defaults(), 15), full = new RegionSearch(DetectorConfig.defaults(), 15).following(false);
            int followed = 0;
            double worstA = 0, worstB = 0;
            for (int i = 0; i < 12; i++) {
                var scene = SceneRenderer.render(SceneSpec.builder().camera(CAM).box(SceneSuites.paperBox()).resting(side, xy[0] + 0.003 * i, xy[1], yaw)
                        .noiseSigma(2).blurSigma(0.5).seed(i + 1).build());
                DetectionResult r = search.detect(scene.image()), w = full.detect(scene.image());
                assertThat(search.lastWasRegions()).isEqualTo(i > 0);
                assertThat(full.lastFollowed()).isZero();
                followed += search.lastFollowed();
                MarkerObservation a = r.markers().get(0), b = w.markers().get(0);
                assertThat(a.side()).isEqualTo(b.side()).isEqualTo(scene.truth().sideUp());
                assertThat(a.bits()).isEqualTo(b.bits());
                double ea = Math.hypot(a.u() - scene.truth().centre().u(), a.v() - scene.truth().centre().v());
                double eb = Math.hypot(b.u() - scene.truth().centre().u(), b.v() - scene.truth().centre().v());
                worstA = Math.max(worstA, ea);
                worstB = Math.max(worstB, eb);
                double[] ka = a.corners(), kb = b.corners();
                for (int j = 0; j < 8; j++) assertThat(ka[j]).isCloseTo(kb[j], within(0.4));
            }
            System.out.printf(java.util.Locale.ROOT, "yaw %.0f: centre error followed %.3f px, full search %.3f px%n", yaw, worstA, worstB);
            assertThat(worstA).as("yaw %.0f", yaw).isLessThan(worstB + 0.1);
            // The first tracked frame has no motion to predict from (the box moved 5 px, beyond the follower's gate), and a
            // marker whose profiles would leave its region (at the image's edge) is searched for as before.
            assertThat(followed).as("yaw %.0f: tracked frames followed", yaw).isGreaterThanOrEqualTo(12 - 3);
        }
    }

    @Test
    void aWholeFrameOnRequestThenRegionsAgain() {
        List<RgbU8> frames = sliding(Side.values()[1], 20);
        RegionSearch search = new RegionSearch(DetectorConfig.defaults(), 15);
        List<Boolean> regions = new ArrayList<>();
        for (int i = 0; i < 6; i++) {
            if (i == 3) search.searchWholeFrameNext(); // a tag arrived whose box no track holds
            assertThat(search.detect(frames.get(i)).found()).isTrue();
            regions.add(search.lastWasRegions());
        }
        assertThat(regions).containsExactly(false, true, true, false, true, true);
    }

    @Test
    void aLostMarkerIsLookedForInTheWholeFrameAtOnce() {
        List<RgbU8> a = sliding(Side.values()[0], 10), b = sliding(Side.values()[0], 10, 0.10);
        RegionSearch search = new RegionSearch(DetectorConfig.defaults(), 15);
        assertThat(search.detect(a.get(0)).found()).isTrue();
        assertThat(search.detect(a.get(1)).found()).isTrue();
        assertThat(search.lastWasRegions()).isTrue();
        // Another box elsewhere: nothing where the last marker was, so the same frame is searched whole.
        MarkerObservation there = new MarkerDetector().detectEveryMarker(b.get(0)).markers().get(0), was = new MarkerDetector().detect(a.get(1)).markers().get(0);
        assertThat(Math.hypot(there.u() - was.u(), there.v() - was.v())).as("the other box is outside the last marker's region").isGreaterThan(12 * was.modulePx());
        DetectionResult r = search.detect(b.get(0));
        assertThat(search.lastWasRegions()).isFalse();
        assertThat(r.found()).isTrue();
        assertThat(r.markers().get(0).u()).isCloseTo(there.u(), within(1e-9));
        search.detect(b.get(1));
        assertThat(search.lastWasRegions()).isTrue();
    }

    @Test
    void aTrackedFrameReadsOnlyItsRegions() {
        // Issue 16: a tracked frame costs its regions, not the frame. The same frames searched twice, the
        // second time with every pixel outside the predicted squares overwritten: the results must not change.
        List<RgbU8> frames = sliding(Side.values()[0], 55);
        List<SearchHint> used = new ArrayList<>();
        MarkerPredictor last = new LastDetections();
        MarkerPredictor recording = new MarkerPredictor() {
            @Override public List<SearchHint> predict() { used.clear(); used.addAll(last.predict()); return last.predict(); }
            @Override public void observe(DetectionResult r) { last.observe(r); }
        };
        RegionSearch clean = new RegionSearch(DetectorConfig.defaults(), 15), blind = new RegionSearch(DetectorConfig.defaults(), recording, 15);
        int tracked = 0;
        for (int i = 0; i < frames.size(); i++) {
            RgbU8 f = frames.get(i);
            DetectionResult a = clean.detect(f);
            if (i > 0) {
                // The hints the blind search will use are its predictor's now: blank everything outside their squares.
                List<SearchHint> hints = new ArrayList<>(last.predict());
                RgbU8 g = new RgbU8(f.data.clone(), f.width, f.height, f.stride, f.offset);
                boolean[] keep = new boolean[f.width * f.height];
                for (SearchHint h : hints) {
                    int[] sq = RegionSearch.square(h, f.width, f.height);
                    for (int y = sq[1]; y < sq[1] + sq[2]; y++) for (int x = sq[0]; x < sq[0] + sq[2]; x++) keep[y * f.width + x] = true;
                }
                for (int y = 0; y < f.height; y++) for (int x = 0; x < f.width; x++)
                    if (!keep[y * f.width + x]) { int v = ((x >> 2) + (y >> 2)) % 2 == 0 ? 0 : 255; g.set(x, y, v, v, v); }
                f = g;
            }
            DetectionResult b = blind.detect(f);
            assertThat(blind.lastWasRegions()).isEqualTo(clean.lastWasRegions());
            if (i == 0) continue;
            assertThat(blind.lastWasRegions()).as("frame %d is tracked", i).isTrue();
            assertThat(used).isNotEmpty();
            tracked++;
            assertThat(b.markers()).hasSameSizeAs(a.markers()).isNotEmpty();
            assertThat(b.markers().get(0).corners()).isEqualTo(a.markers().get(0).corners());
            assertThat(b.markers().get(0).side()).isEqualTo(a.markers().get(0).side());
        }
        assertThat(tracked).isEqualTo(frames.size() - 1);
    }

    @Test
    void everyFrameWholeWithOne() {
        List<RgbU8> frames = sliding(Side.values()[1], 80).subList(0, 3);
        RegionSearch search = new RegionSearch(DetectorConfig.defaults(), 1);
        for (RgbU8 f : frames) {
            assertThat(search.detect(f).found()).isTrue();
            assertThat(search.lastWasRegions()).isFalse();
        }
        assertThatThrownBy(() -> new RegionSearch(DetectorConfig.defaults(), 0)).hasMessageContaining("at least 1");
    }
}

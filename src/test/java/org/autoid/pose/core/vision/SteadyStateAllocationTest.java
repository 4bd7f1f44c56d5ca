package org.autoid.pose.core.vision;

import org.autoid.pose.core.geometry.CameraParams;
import org.autoid.pose.core.sim.SceneRenderer;
import org.autoid.pose.core.sim.SceneSpec;
import org.autoid.pose.core.sim.SceneSuites;
import org.autoid.pose.core.vision.image.RgbU8;
import org.autoid.pose.core.vision.region.RegionSearch;
import org.autoid.pose.core.vision.region.SearchHint;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

import java.lang.management.ManagementFactory;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.SplittableRandom;

import static org.assertj.core.api.Assertions.assertThat;

/**
 * Steady state costs the detector no work arrays (issue 16): after warm-up, the bytes the detecting
 * thread allocates over 100 frames stay within what the results themselves take (the
 * {@link DetectionResult}, its lists, each {@link MarkerObservation} and its copies, the edge fit's
 * and cell reading's small result records, a rejection's message) — no buffer, histogram or image
 * grows with the frame.
 */
class SteadyStateAllocationTest {
    /**
     * Results of one frame with one marker and a rejected candidate or two: measured 1.22–1.39 KB since the detector's
     * lists, stage times, cells' homography, reversed corners and centre are its own (issue 16, p16t; 1.56–1.85 KB
     * before, under 2.5 KB). What is left besides the result: the edge fit's, hole filler's and cell reader's small
     * records and arrays, a rejection's message.
     */
    static final long BOUND_BYTES_PER_FRAME = 1792;

    /**
     * A tracked frame's result and nothing else: the {@link DetectionResult}, its one-marker list and stage times, the
     * followed {@link MarkerObservation} with its corner and bit copies, and the next frame's {@link SearchHint} —
     * measured 350–460 B (issue 16, p16t; 1.24 KB before), bound with a margin.
     */
    static final long TRACKED_BOUND_BYTES_PER_FRAME = 640;

    private static CameraParams camera(int w, int h) {
        CameraParams rig = CameraParams.paperRig();
        return CameraParams.of(w, h, rig.heightM(), rig.fovXDeg(), CameraParams.squarePixelFovY(rig.fovXDeg(), w, h),
                rig.tiltXDeg(), rig.tiltYDeg(), rig.lensK());
    }

    private static long allocatedBytes() {
        var mx = (com.sun.management.ThreadMXBean) ManagementFactory.getThreadMXBean();
        return mx.getThreadAllocatedBytes(Thread.currentThread().getId());
    }

    @ParameterizedTest(name = "{0}x{1}")
    @CsvSource({"640,480", "1280,720"})
    void trackedFramesAllocateOnlyTheirResult(int w, int h) {
        // A box sliding 1 mm and turning 2° a frame, 20 frames out and the same 20 back, followed by the region search's
        // follower on every frame but the whole first one (motion and turn predicted from the last two frames).
        CameraParams cam = camera(w, h);
        SplittableRandom rng = new SplittableRandom(16);
        SceneSpec base = SceneSuites.suite(SceneSuites.NOMINAL, 1, 16).get(0).toBuilder().camera(cam).build();
        var side = base.pose().sideUp();
        double yaw0 = 20;
        double[] xy = SceneSuites.placeMarkerInFrame(cam, base.box(), side, yaw0, rng);
        List<RgbU8> out = new ArrayList<>();
        for (int i = 0; i < 20; i++)
            out.add(SceneRenderer.render(base.toBuilder().resting(side, xy[0] + 0.001 * i, xy[1], yaw0 + 2 * i).seed(i + 1).build()).image());
        List<RgbU8> frames = new ArrayList<>(out);
        for (int i = 18; i > 0; i--) frames.add(out.get(i));
        RegionSearch search = new RegionSearch(DetectorConfig.defaults(), Integer.MAX_VALUE);
        for (int r = 0; r < 400; r++) search.detect(frames.get(r % frames.size())); // JIT warm, buffers sized
        int followed = 0;
        long before = allocatedBytes();
        for (int i = 400; i < 500; i++) {
            DetectionResult d = search.detect(frames.get(i % frames.size()));
            if (search.lastWasRegions() && d.found()) followed += search.lastFollowed();
        }
        long bytes = allocatedBytes() - before;
        System.out.printf(Locale.ROOT, "[allocation tracked %dx%d] %d bytes over 100 frames (%d a frame), %d followed%n", w, h, bytes, bytes / 100, followed);
        // At each turn back the prediction is two steps off; the last position is tried then, and holds.
        assertThat(followed).as("tracked frames followed").isGreaterThanOrEqualTo(95);
        assertThat(bytes / 100).as("bytes allocated a tracked frame in steady state").isLessThanOrEqualTo(TRACKED_BOUND_BYTES_PER_FRAME);
    }

    @ParameterizedTest(name = "{0}x{1}")
    @CsvSource({"320,240", "640,480", "1280,720"})
    void hundredFramesAllocateOnlyTheirResults(int w, int h) {
        CameraParams cam = camera(w, h);
        SplittableRandom rng = new SplittableRandom(16);
        List<RgbU8> frames = new ArrayList<>();
        for (SceneSpec s : SceneSuites.suite(SceneSuites.NOMINAL, 10, 16)) {
            var side = s.pose().sideUp();
            double[] xy = SceneSuites.placeMarkerInFrame(cam, s.box(), side, s.pose().yawDeg(), rng);
            frames.add(SceneRenderer.render(s.toBuilder().camera(cam).resting(side, xy[0], xy[1], s.pose().yawDeg()).build()).image());
        }
        MarkerDetector det = new MarkerDetector();
        for (int r = 0; r < 20; r++) for (RgbU8 f : frames) det.detect(f); // buffers sized, JIT warm
        int found = 0;
        long before = allocatedBytes();
        for (int i = 0; i < 100; i++) if (det.detect(frames.get(i % frames.size())).found()) found++;
        long bytes = allocatedBytes() - before;
        System.out.printf(Locale.ROOT, "[allocation %dx%d] %d bytes over 100 frames (%d a frame), %d with a marker%n", w, h, bytes, bytes / 100, found);
        assertThat(found).as("frames with a marker").isEqualTo(100);
        assertThat(bytes / 100).as("bytes allocated a frame in steady state (a 640x480 gray image is 300 KB)").isLessThanOrEqualTo(BOUND_BYTES_PER_FRAME);
    }
}

package org.autoid.pose.core.vision;

import org.autoid.pose.adapter.image.RenderedScenes;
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
 * Steady state costs the detector nothing but its result (issue 16): after warm-up, the bytes the detecting thread
 * allocates over 100 frames are what the returned result takes (the {@link DetectionResult}, its lists, the
 * {@link MarkerObservation} and its copies, the threshold) — no buffer, scratch object, iterator or message — and
 * nothing at all with the caller's {@link ReusableDetection}.
 *
 * <p>The counts do not depend on the machine's load, and not on the JIT either: the same bytes were measured with
 * escape analysis off ({@code -XX:-DoEscapeAnalysis}), so whether C2 has compiled a method by the measured frames does not
 * matter; the warm-up only sizes the buffers and pools.
 */
class SteadyStateAllocationTest {
    /**
     * A frame's returned result, one marker, no rejection: measured 384 B at all three sizes (issue 16, q16a; 1.25 KB
     * before, when the stages' small records and arrays, the level's intermediate results and the iterators were
     * allocated too). Bound: the result's own size with a quarter's margin (compressed object pointers, surefire's -Xmx2g).
     */
    static final long BOUND_BYTES_PER_FRAME = 512;

    /**
     * With the caller's {@link ReusableDetection}: measured 0–5 B a frame (0–456 B over 100 frames), whole frames and
     * every-marker frames alike (those carry rejections, whose reasons stay unformatted); a few dozen bytes a frame at most.
     */
    static final long REUSABLE_BOUND_BYTES_PER_FRAME = 32;

    /**
     * A tracked frame's result and nothing else: the {@link DetectionResult}, its one-marker list and stage times, the
     * followed {@link MarkerObservation} with its corner and bit copies, and the next frame's {@link SearchHint} —
     * measured 392 B (issue 16, p16t; 1.24 KB before), bound as the whole frame's result.
     */
    static final long TRACKED_BOUND_BYTES_PER_FRAME = 512;

    private static CameraParams camera(int w, int h) {
        CameraParams rig = CameraParams.paperRig();
        return CameraParams.of(w, h, rig.heightM(), rig.fovXDeg(), CameraParams.squarePixelFovY(rig.fovXDeg(), w, h),
                rig.tiltXDeg(), rig.tiltYDeg(), rig.lensK());
    }

    private static long allocatedBytes() {
        var mx = (com.sun.management.ThreadMXBean) ManagementFactory.getThreadMXBean();
        return mx.getThreadAllocatedBytes(Thread.currentThread().getId());
    }

    /** What one reading of {@link #allocatedBytes()} allocates itself (≈ 800 B here), taken off each measurement. */
    private static long readingOverhead() {
        long least = Long.MAX_VALUE;
        for (int i = 0; i < 5; i++) {
            long a = allocatedBytes();
            least = Math.min(least, allocatedBytes() - a);
        }
        return least;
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
        long overhead = readingOverhead(), before = allocatedBytes();
        for (int i = 400; i < 500; i++) {
            DetectionResult d = search.detect(frames.get(i % frames.size()));
            if (search.lastWasRegions() && d.found()) followed += search.lastFollowed();
        }
        long bytes = allocatedBytes() - before - overhead;
        System.out.printf(Locale.ROOT, "[allocation tracked %dx%d] %d bytes over 100 frames (%d a frame), %d followed%n", w, h, bytes, bytes / 100, followed);
        // At each turn back the prediction is two steps off; the last position is tried then, and holds.
        assertThat(followed).as("tracked frames followed").isGreaterThanOrEqualTo(95);
        assertThat(bytes / 100).as("bytes allocated a tracked frame in steady state").isLessThanOrEqualTo(TRACKED_BOUND_BYTES_PER_FRAME);
    }

    /** Ten nominal frames of this size, each with its marker in view. */
    private static List<RgbU8> nominalFrames(int w, int h) {
        CameraParams cam = camera(w, h);
        SplittableRandom rng = new SplittableRandom(16);
        List<RgbU8> frames = new ArrayList<>();
        for (SceneSpec s : SceneSuites.suite(SceneSuites.NOMINAL, 10, 16)) {
            var side = s.pose().sideUp();
            double[] xy = SceneSuites.placeMarkerInFrame(cam, s.box(), side, s.pose().yawDeg(), rng);
            frames.add(SceneRenderer.render(s.toBuilder().camera(cam).resting(side, xy[0], xy[1], s.pose().yawDeg()).build()).image());
        }
        return frames;
    }

    @ParameterizedTest(name = "{0}x{1}")
    @CsvSource({"320,240", "640,480", "1280,720"})
    void hundredFramesAllocateOnlyTheirResults(int w, int h) {
        List<RgbU8> frames = nominalFrames(w, h);
        MarkerDetector det = new MarkerDetector();
        for (int r = 0; r < 50; r++) for (RgbU8 f : frames) det.detect(f); // buffers sized, JIT warm
        int found = 0;
        long overhead = readingOverhead(), before = allocatedBytes();
        for (int i = 0; i < 100; i++) if (det.detect(frames.get(i % frames.size())).found()) found++;
        long bytes = allocatedBytes() - before - overhead;
        System.out.printf(Locale.ROOT, "[allocation %dx%d] %d bytes over 100 frames (%d a frame), %d with a marker%n", w, h, bytes, bytes / 100, found);
        assertThat(found).as("frames with a marker").isEqualTo(100);
        assertThat(bytes / 100).as("bytes allocated a frame in steady state: the returned result only").isLessThanOrEqualTo(BOUND_BYTES_PER_FRAME);
    }

    /** Whole frames (coarse levels first) and every-marker frames (full resolution, with rejections) into a reusable result. */
    @ParameterizedTest(name = "{0}x{1}, every marker {2}")
    @CsvSource({"320,240,false", "640,480,false", "1280,720,false", "320,240,true", "640,480,true", "1280,720,true"})
    void aReusableResultMakesFramesAllocateNothing(int w, int h, boolean everyMarker) {
        List<RgbU8> frames = nominalFrames(w, h);
        MarkerDetector det = new MarkerDetector();
        ReusableDetection into = new ReusableDetection();
        for (int r = 0; r < 50; r++) for (RgbU8 f : frames) detect(det, f, into, everyMarker); // buffers and slots sized, JIT warm
        int found = 0, rejections = 0;
        long overhead = readingOverhead(), before = allocatedBytes();
        for (int i = 0; i < 100; i++) {
            if (detect(det, frames.get(i % frames.size()), into, everyMarker).found()) found++;
            rejections += into.rejectionCount();
        }
        long bytes = allocatedBytes() - before - overhead;
        System.out.printf(Locale.ROOT, "[allocation reusable %dx%d%s] %d bytes over 100 frames (%d a frame), %d with a marker, %d rejections%n",
                w, h, everyMarker ? " every marker" : "", bytes, bytes / 100, found, rejections);
        assertThat(found).as("frames with a marker").isEqualTo(100);
        if (everyMarker) assertThat(rejections).as("rejections (their reasons must not be formatted per frame)").isPositive();
        assertThat(bytes / 100).as("bytes allocated a frame in steady state with a reusable result").isLessThanOrEqualTo(REUSABLE_BOUND_BYTES_PER_FRAME);
    }

    /**
     * The rarer paths too, with the reusable result: the blur model (motion-blur), the glare ladder, the second candidate path and
     * three-edge rectangles (highlight, real-light), tile thresholds and the second path over a whole frame without a marker
     * (empty-table). Main allocated 29–351 KB a frame on these frames (the returned result: its rejection texts, the second
     * path's lists, the blur model's homographies), with the returned result now 0.4–90 KB (mostly the texts).
     */
    @ParameterizedTest(name = "{0}, every marker {1}")
    @CsvSource({"motion-blur,false", "highlight,false", "real-light,false", "real-light,true", "empty-table,true"})
    void theRarerPathsAllocateNothingEither(String suite, boolean everyMarker) {
        List<RgbU8> frames = new ArrayList<>();
        for (SceneSpec s : SceneSuites.suite(suite, 10, 2002, 640, 480)) frames.add(RenderedScenes.renderWithJpeg(s).image());
        MarkerDetector det = new MarkerDetector();
        ReusableDetection into = new ReusableDetection();
        for (int r = 0; r < 30; r++) for (RgbU8 f : frames) detect(det, f, into, everyMarker); // buffers and slots sized
        int rejections = 0;
        long overhead = readingOverhead(), before = allocatedBytes();
        for (int i = 0; i < 100; i++) rejections += detect(det, frames.get(i % frames.size()), into, everyMarker).rejectionCount();
        long bytes = allocatedBytes() - before - overhead;
        System.out.printf(Locale.ROOT, "[allocation reusable %s 640x480%s] %d bytes over 100 frames (%d a frame), %d rejections%n",
                suite, everyMarker ? " every marker" : "", bytes, bytes / 100, rejections);
        assertThat(bytes / 100).as("bytes allocated a frame in steady state with a reusable result").isLessThanOrEqualTo(REUSABLE_BOUND_BYTES_PER_FRAME);
    }

    private static ReusableDetection detect(MarkerDetector det, RgbU8 f, ReusableDetection into, boolean everyMarker) {
        return everyMarker ? det.detectEveryMarker(f, into) : det.detect(f, into);
    }
}

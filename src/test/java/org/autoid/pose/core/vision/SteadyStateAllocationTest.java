package org.autoid.pose.core.vision;

import org.autoid.pose.core.geometry.CameraParams;
import org.autoid.pose.core.sim.SceneRenderer;
import org.autoid.pose.core.sim.SceneSpec;
import org.autoid.pose.core.sim.SceneSuites;
import org.autoid.pose.core.vision.image.RgbU8;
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
     * Results of one frame with one marker and a rejected candidate or two: measured 1.56–1.72 KB since the
     * detector's homography, polarity order, ranking and vanishing point stopped allocating (issue 16, n16; 2.3–2.5 KB
     * before, under a 4 KB bound).
     */
    static final long BOUND_BYTES_PER_FRAME = 2560;

    @ParameterizedTest(name = "{0}x{1}")
    @CsvSource({"320,240", "640,480", "1280,720"})
    void hundredFramesAllocateOnlyTheirResults(int w, int h) {
        CameraParams rig = CameraParams.paperRig();
        CameraParams cam = CameraParams.of(w, h, rig.heightM(), rig.fovXDeg(), CameraParams.squarePixelFovY(rig.fovXDeg(), w, h),
                rig.tiltXDeg(), rig.tiltYDeg(), rig.lensK());
        SplittableRandom rng = new SplittableRandom(16);
        List<RgbU8> frames = new ArrayList<>();
        for (SceneSpec s : SceneSuites.suite(SceneSuites.NOMINAL, 10, 16)) {
            var side = s.pose().sideUp();
            double[] xy = SceneSuites.placeMarkerInFrame(cam, s.box(), side, s.pose().yawDeg(), rng);
            frames.add(SceneRenderer.render(s.toBuilder().camera(cam).resting(side, xy[0], xy[1], s.pose().yawDeg()).build()).image());
        }
        MarkerDetector det = new MarkerDetector();
        for (int r = 0; r < 20; r++) for (RgbU8 f : frames) det.detect(f); // buffers sized, JIT warm
        var mx = (com.sun.management.ThreadMXBean) ManagementFactory.getThreadMXBean();
        long id = Thread.currentThread().getId();
        int found = 0;
        long before = mx.getThreadAllocatedBytes(id);
        for (int i = 0; i < 100; i++) if (det.detect(frames.get(i % frames.size())).found()) found++;
        long bytes = mx.getThreadAllocatedBytes(id) - before;
        System.out.printf(Locale.ROOT, "[allocation %dx%d] %d bytes over 100 frames (%d a frame), %d with a marker%n", w, h, bytes, bytes / 100, found);
        assertThat(found).as("frames with a marker").isEqualTo(100);
        assertThat(bytes / 100).as("bytes allocated a frame in steady state (a 640x480 gray image is 300 KB)").isLessThanOrEqualTo(BOUND_BYTES_PER_FRAME);
    }
}

package org.autoid.pose.station;

import org.autoid.pose.core.sim.SceneRenderer;
import org.autoid.pose.adapter.camera.SimulatedCamera;
import org.autoid.pose.core.vision.DetectorConfig;
import org.autoid.pose.core.vision.image.RgbU8;
import org.autoid.pose.core.vision.region.ChangeDetector;
import org.autoid.pose.core.vision.region.RegionSearch;

/**
 * Issue 16: a tracked frame's code — the change grid, the region search, the marker follower — runs
 * once a frame, and HotSpot compiles a method fully (C2) only after some thousands of calls: at
 * 30 frames/s about three minutes, during which a tracked frame costs about twice what it costs
 * compiled (docs/performance.md, "Fourth pass"). {@code station --bench} measures the steady state a
 * station running for minutes is in, so before its clock starts it follows a rendered marker sliding
 * across a frame {@link #FRAMES} times (about half a second of one core) on its own detector; the
 * compiled code is the JVM's, shared by every thread. A station itself does not do this: the first
 * minutes' slower tracked frames are still a hundredth of the frame period.
 */
public final class TrackedPathWarmUp {
    /** Tracked frames followed: past C2's thresholds for the per-frame methods (Tier4 ≈ 5 000 calls) with a margin. */
    public static final int FRAMES = 12_000;
    /** Frame size and how far the marker slides (px) before it turns back. */
    private static final int WIDTH = 640, HEIGHT = 480, SLIDE = 48;

    private TrackedPathWarmUp() {}

    /** Follows the rendered marker through {@code frames} frames; returns on how many the follower gave the marker. */
    public static int run(DetectorConfig cfg, int frames) {
        // One frame SLIDE px wider than the view; views of it at growing offsets move the marker a pixel a frame.
        SimulatedCamera.Placement p = SimulatedStation.defaultAnimation(AntennaField.DEFAULT).apply(0);
        RgbU8 wide = SceneRenderer.render(SimulatedStation.scene(WIDTH + SLIDE, HEIGHT, 2).toBuilder()
                .resting(p.side(), p.x(), p.y(), p.yawDeg()).seed(16).build()).image();
        RegionSearch search = new RegionSearch(cfg, Integer.MAX_VALUE);
        ChangeDetector change = ChangeDetector.interleaved();
        int followed = 0;
        for (int i = 0; i < frames; i++) {
            int phase = i % (2 * SLIDE), x = phase < SLIDE ? phase : 2 * SLIDE - phase;
            RgbU8 view = new RgbU8(wide.data, WIDTH, HEIGHT, wide.stride, wide.index(x, 0));
            if (change.changedOutside(view, search.expected())) search.searchWholeFrameNext();
            search.detect(view);
            if (search.lastWasRegions() && search.lastFollowed() > 0) followed++;
        }
        return followed;
    }
}

package org.autoid.pose.station;

import org.autoid.pose.adapter.camera.SimulatedCamera;
import org.autoid.pose.core.sim.SceneRenderer;
import org.autoid.pose.core.vision.DetectorConfig;
import org.autoid.pose.core.vision.image.RgbU8;
import org.autoid.pose.core.vision.region.ChangeDetector;
import org.autoid.pose.core.vision.region.RegionSearch;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

import java.util.concurrent.atomic.AtomicBoolean;

/**
 * Issue 16: a tracked frame's code — the change grid, the region search, the marker follower — runs
 * once a frame, and HotSpot compiles a method fully (C2) only after some thousands of calls: at
 * 30 frames/s about three minutes, during which a tracked frame costs about twice what it costs
 * compiled (docs/performance.md, "Fourth pass"). So once per JVM, when the first station starts, a
 * daemon thread follows a rendered marker sliding across a frame {@link #FRAMES} times (about half a
 * second of one core) on its own detector; the compiled code is the JVM's, shared by every thread.
 * What it runs is what a tracked frame runs; it touches nothing of the station.
 */
final class TrackedPathWarmUp {
    private static final Logger log = LoggerFactory.getLogger(TrackedPathWarmUp.class);
    /** Tracked frames followed: past C2's thresholds for the per-frame methods (Tier4 ≈ 5 000 calls) with a margin. */
    static final int FRAMES = 12_000;
    /** Frame size and how far the marker slides (px) before it turns back. */
    private static final int WIDTH = 640, HEIGHT = 480, SLIDE = 48;
    private static final AtomicBoolean started = new AtomicBoolean();

    private TrackedPathWarmUp() {}

    /** Starts the warm-up unless one has run in this JVM; returns at once. */
    static void startOnce(DetectorConfig cfg) {
        if (!started.compareAndSet(false, true)) return;
        Thread t = new Thread(() -> {
            try {
                run(cfg, FRAMES);
            } catch (RuntimeException e) {
                log.debug("tracked-path warm-up stopped: {}", e.toString()); // only speed is at stake
            }
        }, "tracked-path-warm-up");
        t.setDaemon(true);
        t.setPriority(Thread.MIN_PRIORITY);
        t.start();
    }

    /** Follows the rendered marker through {@code frames} frames; returns on how many the follower gave the marker. */
    static int run(DetectorConfig cfg, int frames) {
        // One frame SLIDE px wider than the view; views of it at growing offsets move the marker a pixel a frame.
        SimulatedCamera.Placement p = SimulatedStation.defaultAnimation(AntennaField.DEFAULT).apply(0);
        RgbU8 wide = SceneRenderer.render(SimulatedStation.scene(WIDTH + SLIDE, HEIGHT, 2).toBuilder()
                .resting(p.side(), p.x(), p.y(), p.yawDeg()).seed(16).build()).image();
        RegionSearch search = new RegionSearch(cfg, Integer.MAX_VALUE);
        ChangeDetector change = new ChangeDetector();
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

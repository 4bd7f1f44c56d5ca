package org.autoid.pose.station;

import org.autoid.pose.adapter.camera.Frame;
import org.autoid.pose.core.vision.DetectionResult;
import org.autoid.pose.core.vision.image.RgbU8;

import java.time.Instant;
import java.util.Objects;

/**
 * The processed frame: its pixels and what the detector found in it (for an overlay), its
 * sequence number, when it was captured and how long each stage took.
 *
 * @param seq         the source's frame sequence number (strictly increasing between events)
 * @param time        capture time
 * @param image       the frame (never modified)
 * @param detection   markers and rejections; null when detection could not run (wrong size)
 * @param timings     per stage
 * @param dropped     frames captured since the previous processed frame that were replaced in the
 *                    single slot before detection took them (latest frame wins)
 * @param source      the frame source's description
 * @param name        the frame's own name (a file), or null
 * @param reader      the reader's state while it is not connected (e.g. {@code reconnecting}), else null
 */
public record FrameInfo(long seq, Instant time, RgbU8 image, DetectionResult detection, Timings timings,
                        long dropped, String source, String name, String reader) {
    public FrameInfo {
        Objects.requireNonNull(time, "time");
        Objects.requireNonNull(image, "image");
        Objects.requireNonNull(timings, "timings");
    }

    public FrameInfo(long seq, Instant time, RgbU8 image, DetectionResult detection, Timings timings, long dropped, String source,
                     String name) {
        this(seq, time, image, detection, timings, dropped, source, name, null);
    }

    static FrameInfo of(Frame f, DetectionResult d, Timings t, long dropped, String source) {
        return new FrameInfo(f.seq(), f.time(), f.image(), d, t, dropped, source, f.name());
    }

    static FrameInfo of(Frame f, DetectionResult d, Timings t, long dropped, String source, String reader) {
        return new FrameInfo(f.seq(), f.time(), f.image(), d, t, dropped, source, f.name(), reader);
    }

    /**
     * Milliseconds per stage.
     *
     * @param captureMs time the source took to produce the frame (decode, render, driver)
     * @param waitMs    from capture until detection took the frame from the slot
     * @param detectMs  marker detection
     * @param poseMs    matching markers to boxes and solving the poses
     * @param latencyMs from capture to this event (end to end)
     * @param regionsOnly detection searched only around the expected markers (a tracked frame)
     * @param trackMs   of {@code poseMs}: the tracker and binder (issue 13)
     * @param changeMs  of {@code detectMs}: the change grid and arrival check before the search (issue 16's breakdown)
     */
    public record Timings(double captureMs, double waitMs, double detectMs, double poseMs, double latencyMs, boolean regionsOnly,
                          double trackMs, double changeMs) {
        public Timings(double captureMs, double waitMs, double detectMs, double poseMs, double latencyMs) {
            this(captureMs, waitMs, detectMs, poseMs, latencyMs, false, 0, 0);
        }
    }
}

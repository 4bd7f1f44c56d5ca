package org.autoid.pose.adapter.camera;

import org.autoid.pose.core.vision.image.RgbU8;

import java.time.Instant;
import java.util.Objects;

/**
 * One captured frame. The image is never written to after capture (sources hand out a fresh
 * buffer per frame, or the same never-modified buffer again when they loop), so a frame can be
 * shared between threads and kept by listeners.
 *
 * @param image        the pixels
 * @param seq          the source's sequence number: strictly increasing over the source's life,
 *                     across reconnects (a gap means frames the source skipped or failed to decode)
 * @param time         wall-clock capture time
 * @param captureNanos {@link System#nanoTime()} at capture, for latencies
 * @param captureMs    how long the source took to produce it (decode, render, driver call)
 * @param name         what the frame is called where it came from (a file name), or null
 * @param still        a still picture (an image file), not a frame of a live feed: the next frame may show
 *                     another scene, and the reader did not watch the picture being taken, so a box in it
 *                     gets its pose from the frame alone (docs/station.md "Stills and live feeds")
 */
public record Frame(RgbU8 image, long seq, Instant time, long captureNanos, double captureMs, String name, boolean still) {
    public Frame {
        Objects.requireNonNull(image, "image");
        Objects.requireNonNull(time, "time");
    }

    /** A frame of a live feed, named where it came from. */
    public Frame(RgbU8 image, long seq, Instant time, long captureNanos, double captureMs, String name) {
        this(image, seq, time, captureNanos, captureMs, name, false);
    }

    /** A frame of a live feed, without a name. */
    public Frame(RgbU8 image, long seq, Instant time, long captureNanos, double captureMs) {
        this(image, seq, time, captureNanos, captureMs, null, false);
    }
}

package org.autoid.pose.app.gui.model;

import org.autoid.pose.core.geometry.CameraParams;
import org.autoid.pose.core.pose.FramePose;
import org.autoid.pose.core.sim.GroundTruth;
import org.autoid.pose.core.vision.DetectionResult;
import org.autoid.pose.core.vision.image.RgbU8;

import java.util.List;
import java.util.Objects;

/**
 * Everything the window shows about one processed frame. Built off the FX thread by a feed (the
 * station on any source, or the renderer alone) and handed to {@link FrameSink#accept}.
 * The frame's pixels must not be changed after it is handed over.
 *
 * @param frame     the camera image (raw, distorted pixels)
 * @param camera    the camera it was taken (or rendered) with
 * @param detection what the detector found
 * @param pose      the pose chosen from the detection, or why there is none
 * @param timings   per-stage latencies in pipeline order (capture/render, the detector's stages, pose)
 * @param source    where the frame came from ("simulator", a file name, ...)
 * @param truth     the simulator's ground truth, null for real frames
 */
public record FrameResult(RgbU8 frame, CameraParams camera, DetectionResult detection, FramePose pose,
                          List<StageTime> timings, String source, GroundTruth truth) {
    public FrameResult {
        Objects.requireNonNull(frame, "frame");
        Objects.requireNonNull(camera, "camera");
        Objects.requireNonNull(pose, "pose");
        timings = List.copyOf(timings);
    }

    /** One stage's latency. */
    public record StageTime(String name, long nanos) {
        public double millis() { return nanos / 1e6; }
    }

    public long totalNanos() { long t = 0; for (StageTime s : timings) t += s.nanos(); return t; }
}

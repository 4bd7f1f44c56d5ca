package org.autoid.pose.app.gui.model;

import org.autoid.pose.adapter.camera.SimulatedTableCamera;
import org.autoid.pose.core.geometry.CameraParams;
import org.autoid.pose.core.pose.FramePose;
import org.autoid.pose.core.sim.GroundTruth;
import org.autoid.pose.core.vision.DetectionResult;
import org.autoid.pose.core.vision.image.RgbU8;
import org.autoid.pose.station.TagResult;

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
 * @param seq       the source's frame number (0 when the feed does not number its frames)
 * @param state     when there is no pose and that is a normal state of the table, not a failure
 *                  ("no tag in the reader's field", "looking up …", no marker, ambiguous): its words,
 *                  shown neutral; null for a pose or an error (shown red)
 * @param tags      (issue 13) every tag in the field this frame (EPC, track, binding rule or why
 *                  none); empty when the feed has no station
 * @param boxes     (issue 13) the simulated table's truth per box this frame; empty for other sources
 */
public record FrameResult(RgbU8 frame, CameraParams camera, DetectionResult detection, FramePose pose,
                          List<StageTime> timings, String source, GroundTruth truth, long seq, String state,
                          List<TagResult> tags, List<SimulatedTableCamera.BoxTruth> boxes) {
    public FrameResult {
        Objects.requireNonNull(frame, "frame");
        Objects.requireNonNull(camera, "camera");
        Objects.requireNonNull(pose, "pose");
        timings = List.copyOf(timings);
        tags = tags == null ? List.of() : List.copyOf(tags);
        boxes = boxes == null ? List.of() : List.copyOf(boxes);
    }

    /** A frame without the station's per-tag results (the renderer-only feed, older callers). */
    public FrameResult(RgbU8 frame, CameraParams camera, DetectionResult detection, FramePose pose,
                       List<StageTime> timings, String source, GroundTruth truth, long seq, String state) {
        this(frame, camera, detection, pose, timings, source, truth, seq, state, List.of(), List.of());
    }

    /** A frame without a number. */
    public FrameResult(RgbU8 frame, CameraParams camera, DetectionResult detection, FramePose pose,
                       List<StageTime> timings, String source, GroundTruth truth) {
        this(frame, camera, detection, pose, timings, source, truth, 0, stateOf(pose));
    }

    /** No marker and ambiguous are states of the scene; {@code ERROR} is a failure. */
    public static String stateOf(FramePose pose) {
        return switch (pose.status()) {
            case NO_MARKER, AMBIGUOUS -> pose.status().word + ": " + pose.message();
            case OK, ERROR -> null;
        };
    }

    /** A failure of a device or of the data (shown red), as opposed to a pose or a state. */
    public boolean isError() { return pose.status() == org.autoid.pose.core.pose.FrameStatus.ERROR && state == null; }

    /** One stage's latency. */
    public record StageTime(String name, long nanos) {
        public double millis() { return nanos / 1e6; }
    }

    public long totalNanos() { long t = 0; for (StageTime s : timings) t += s.nanos(); return t; }
}

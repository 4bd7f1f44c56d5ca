package org.autoid.pose.station;

import java.time.Instant;

/**
 * The camera's state changed, or one frame failed. {@code STREAMING}: frames arrive (sent on the
 * first frame and after each recovery); {@code FRAME_ERROR}: one frame was bad (corrupt JPEG, bad
 * file) and skipped; {@code LOST}: the device or stream went away, the station keeps trying;
 * {@code ENDED}: the source has no more frames (a folder played once, a camera that cannot open).
 */
public record CameraEvent(Instant time, State state, String source, String message) implements StationEvent {
    public enum State { STREAMING, FRAME_ERROR, LOST, ENDED }
}

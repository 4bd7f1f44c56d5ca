package org.autoid.pose.station;

import java.util.List;
import java.util.Objects;

/** The one tag in the field, but the frame could not be used (e.g. its size is not the camera file's). */
public record FrameErrorEvent(FrameInfo frame, TagResult result) implements FrameEvent {
    public FrameErrorEvent {
        Objects.requireNonNull(frame, "frame");
        Objects.requireNonNull(result, "result");
    }

    @Override
    public List<TagResult> results() {
        return List.of(result);
    }
}

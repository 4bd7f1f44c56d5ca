package org.autoid.pose.station;

import java.util.List;
import java.util.Objects;

/** The one tag in the field and its box's pose in this frame (result().pose() is OK). */
public record PoseEvent(FrameInfo frame, TagResult result) implements FrameEvent {
    public PoseEvent {
        Objects.requireNonNull(frame, "frame");
        Objects.requireNonNull(result, "result");
    }

    @Override
    public List<TagResult> results() {
        return List.of(result);
    }
}

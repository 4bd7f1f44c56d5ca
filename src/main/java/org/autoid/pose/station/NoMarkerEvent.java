package org.autoid.pose.station;

import java.util.List;
import java.util.Objects;

/** The one tag in the field, but no marker in the frame fits its box. */
public record NoMarkerEvent(FrameInfo frame, TagResult result) implements FrameEvent {
    public NoMarkerEvent {
        Objects.requireNonNull(frame, "frame");
        Objects.requireNonNull(result, "result");
    }

    @Override
    public List<TagResult> results() {
        return List.of(result);
    }
}

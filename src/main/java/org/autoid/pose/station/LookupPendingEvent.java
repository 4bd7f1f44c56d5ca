package org.autoid.pose.station;

import java.util.List;
import java.util.Objects;

/** The one tag in the field, its ObjectInfo lookup still running (the frame was detected all the same). */
public record LookupPendingEvent(FrameInfo frame, TagResult result) implements FrameEvent {
    public LookupPendingEvent {
        Objects.requireNonNull(frame, "frame");
        Objects.requireNonNull(result, "result");
    }

    @Override
    public List<TagResult> results() {
        return List.of(result);
    }
}

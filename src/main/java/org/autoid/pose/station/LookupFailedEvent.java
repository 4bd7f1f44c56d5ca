package org.autoid.pose.station;

import java.util.List;
import java.util.Objects;

/** The one tag in the field, but its ObjectInfo could not be found (ONS/PML failed or timed out; retried later). */
public record LookupFailedEvent(FrameInfo frame, TagResult result) implements FrameEvent {
    public LookupFailedEvent {
        Objects.requireNonNull(frame, "frame");
        Objects.requireNonNull(result, "result");
    }

    @Override
    public List<TagResult> results() {
        return List.of(result);
    }
}

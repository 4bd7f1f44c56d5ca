package org.autoid.pose.station;

import java.util.List;
import java.util.Objects;

/** The one tag in the field, and several markers fit its box: reported, never guessed. */
public record AmbiguousEvent(FrameInfo frame, TagResult result) implements FrameEvent {
    public AmbiguousEvent {
        Objects.requireNonNull(frame, "frame");
        Objects.requireNonNull(result, "result");
    }

    @Override
    public List<TagResult> results() {
        return List.of(result);
    }
}

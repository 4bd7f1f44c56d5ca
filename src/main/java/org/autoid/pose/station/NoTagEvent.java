package org.autoid.pose.station;

import java.util.List;
import java.util.Objects;

/** No tag in the reader's field: the frame was detected (markers for an overlay) but no pose is made. */
public record NoTagEvent(FrameInfo frame) implements FrameEvent {
    public NoTagEvent {
        Objects.requireNonNull(frame, "frame");
    }

    @Override
    public List<TagResult> results() {
        return List.of();
    }
}

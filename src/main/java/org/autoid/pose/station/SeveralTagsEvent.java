package org.autoid.pose.station;

import java.util.List;
import java.util.Objects;

/**
 * Several tags in the field: one result per tag, markers matched to boxes by the module each
 * box's PML implies. A tag whose marker cannot be told apart from another box's (same module)
 * is {@link TagResult.Status#AMBIGUOUS}, never guessed.
 */
public record SeveralTagsEvent(FrameInfo frame, List<TagResult> results) implements FrameEvent {
    public SeveralTagsEvent {
        Objects.requireNonNull(frame, "frame");
        results = List.copyOf(results);
    }

    /** The results with a pose. */
    public List<TagResult> poses() {
        return results.stream().filter(r -> r.status() == TagResult.Status.OK).toList();
    }
}

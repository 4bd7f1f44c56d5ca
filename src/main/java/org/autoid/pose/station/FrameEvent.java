package org.autoid.pose.station;

import java.time.Instant;
import java.util.List;

/**
 * The outcome of one processed frame: which of these depends on the reader's field when the
 * frame was processed ({@link NoTagEvent}: none; {@link SeveralTagsEvent}: more than one; else
 * the one tag's outcome). {@link #results()} holds one {@link TagResult} per tag in the field.
 */
public sealed interface FrameEvent extends StationEvent
        permits PoseEvent, NoTagEvent, SeveralTagsEvent, NoMarkerEvent, AmbiguousEvent, LookupFailedEvent,
        LookupPendingEvent, FrameErrorEvent {

    FrameInfo frame();

    List<TagResult> results();

    @Override
    default Instant time() {
        return frame().time();
    }

    /** The frame event for {@code results} (one per tag in the field, in arrival order). */
    static FrameEvent of(FrameInfo frame, List<TagResult> results) {
        if (results.isEmpty()) return new NoTagEvent(frame);
        if (results.size() > 1) return new SeveralTagsEvent(frame, results);
        TagResult r = results.get(0);
        return switch (r.status()) {
            case OK -> new PoseEvent(frame, r);
            case NO_MARKER -> new NoMarkerEvent(frame, r);
            case AMBIGUOUS -> new AmbiguousEvent(frame, r);
            case LOOKUP_FAILED -> new LookupFailedEvent(frame, r);
            case LOOKUP_PENDING -> new LookupPendingEvent(frame, r);
            case ERROR -> new FrameErrorEvent(frame, r);
        };
    }
}

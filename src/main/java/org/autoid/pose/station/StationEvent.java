package org.autoid.pose.station;

import java.time.Instant;

/**
 * Everything the station tells its listeners. Immutable. Frame events ({@link FrameEvent}) come
 * exactly one per processed frame, in frame order; the others report the reader's field, the
 * Auto-ID lookups and the state of the devices as they change.
 */
public sealed interface StationEvent
        permits FrameEvent, TagArrivedEvent, TagDepartedEvent, ObjectInfoEvent, CameraEvent, ReaderEvent, TagBindingEvent {
    /** When the event was made. */
    Instant time();
}

package org.autoid.pose.station;

import org.autoid.pose.adapter.reader.TagRead;

import java.time.Instant;

/**
 * A tag left the reader's field ({@code lastSeen}: its last sighting); {@code reason} is
 * {@code departed} (missed by successful reads) or {@code reader offline} (no successful read for
 * the departure rule's time).
 */
public record TagDepartedEvent(Instant time, TagRead lastSeen, String reason) implements StationEvent {
    public static final String DEPARTED = "departed", READER_OFFLINE = "reader offline";

    public TagDepartedEvent(Instant time, TagRead lastSeen) {
        this(time, lastSeen, DEPARTED);
    }
}

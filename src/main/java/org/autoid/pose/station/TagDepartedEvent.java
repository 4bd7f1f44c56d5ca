package org.autoid.pose.station;

import org.autoid.pose.adapter.reader.TagRead;

import java.time.Instant;

/** A tag left the reader's field ({@code lastSeen}: its last sighting). */
public record TagDepartedEvent(Instant time, TagRead lastSeen) implements StationEvent {}

package org.autoid.pose.station;

import org.autoid.pose.adapter.reader.TagRead;
import org.autoid.pose.core.autoid.Epc;

import java.time.Instant;
import java.util.Optional;

/** A tag entered the reader's field (its ObjectInfo lookup starts now unless cached). */
public record TagArrivedEvent(Instant time, TagRead tag, Optional<Epc> epc) implements StationEvent {}

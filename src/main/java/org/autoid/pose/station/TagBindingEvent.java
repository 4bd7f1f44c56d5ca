package org.autoid.pose.station;

import java.time.Instant;

/**
 * An EPC was bound to a table track or unbound from it (issue 13): {@code kind} {@code bound} or
 * {@code unbound}, the rule of the binding ({@code module}, {@code arrival}, {@code zone}) and why.
 * Published just before the frame event of the frame that decided it.
 */
public record TagBindingEvent(Instant time, String kind, String epcHex, long trackId, String boundBy, String reason)
        implements StationEvent {}

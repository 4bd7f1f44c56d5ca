package org.autoid.pose.station;

import org.autoid.pose.core.autoid.ObjectInfo;

import java.time.Instant;
import java.util.Optional;

/**
 * An ObjectInfo lookup (ONS → PML) finished for a tag: {@code info} on success, else
 * {@code error} says why (timeouts included). Lookups are cached per EPC class; a failed one
 * is tried again after the station's retry delay.
 *
 * @param lookupMs how long ONS + PML took
 */
public record ObjectInfoEvent(Instant time, String epcHex, Optional<ObjectInfo> info, String error, double lookupMs)
        implements StationEvent {
    public boolean ok() {
        return info.isPresent();
    }
}

package org.autoid.pose.station;

import org.autoid.pose.core.autoid.ObjectInfo;

/**
 * Where the ONS → PML lookup of an EPC's class stands (the paper's §5.2 step 2): still running,
 * found the box, or failed (and when, so it can be retried).
 */
public sealed interface LookupState permits LookupState.Pending, LookupState.Found, LookupState.Failed {
    record Pending() implements LookupState {}

    record Found(ObjectInfo info) implements LookupState {}

    /** @param atNanos {@link System#nanoTime()} when it failed */
    record Failed(String error, long atNanos) implements LookupState {}
}

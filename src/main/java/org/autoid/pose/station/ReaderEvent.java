package org.autoid.pose.station;

import org.autoid.pose.adapter.reader.ConnectionStatus;

import java.time.Instant;

/**
 * The reader's connection changed ({@code status}), or reads started failing ({@code readError}
 * non-empty: sent on the first failure of a run of failures). Tags stay in the field while reads
 * fail: a pulled cable is not every box leaving.
 */
public record ReaderEvent(Instant time, ConnectionStatus status, String readError) implements StationEvent {}

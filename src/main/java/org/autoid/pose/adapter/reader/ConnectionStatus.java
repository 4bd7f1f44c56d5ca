package org.autoid.pose.adapter.reader;

import java.time.Instant;
import java.util.Objects;

/** A connection state with the reason it was entered (empty when there is nothing to say). */
public record ConnectionStatus(ConnectionState state, String reason, Instant since) {
    public ConnectionStatus {
        Objects.requireNonNull(state, "state");
        reason = reason == null ? "" : reason;
        Objects.requireNonNull(since, "since");
    }

    @Override
    public String toString() {
        return reason.isEmpty() ? state.name() : state + " (" + reason + ")";
    }
}

package org.autoid.pose.adapter.reader;

/** Told about every change of {@link ConnectionStatus}. */
@FunctionalInterface
public interface ConnectionListener {
    void onConnectionStatus(ConnectionStatus status);
}

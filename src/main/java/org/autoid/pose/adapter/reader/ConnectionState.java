package org.autoid.pose.adapter.reader;

/** Where the link to the reader stands. */
public enum ConnectionState {
    /** Not yet connected (before the first attempt). */
    DISCONNECTED,
    /** Link open, reader configured and answering. */
    CONNECTED,
    /** Link lost or an attempt failed; the driver retries with back-off. */
    RECONNECTING,
    /** Gave up after the configured number of attempts; {@code connect()} starts over. */
    FAILED,
    /** Closed by the application. */
    CLOSED
}

package org.autoid.pose.adapter.reader;

import java.io.Closeable;
import java.io.IOException;

/**
 * A byte pipe to a BRI reader (serial port, TCP socket, or an in-process simulator). Reads
 * wait at most a short poll interval so callers can keep their own deadlines.
 */
public interface BriLink extends Closeable {

    /**
     * Reads what is available, waiting at most the link's poll interval.
     *
     * @return bytes read; 0 when nothing arrived in the interval; -1 when the far end closed
     * @throws IOException when the link failed (e.g. the USB adapter vanished)
     */
    int read(byte[] buffer) throws IOException;

    void write(byte[] data) throws IOException;

    /** For logs: port name or host:port. */
    String describe();

    /** Idempotent. */
    @Override
    void close();

    /** Opens a fresh link; the driver calls it on every (re)connect. */
    @FunctionalInterface
    interface Opener {
        BriLink open() throws IOException;
    }
}

package org.autoid.pose.station;

import org.autoid.pose.adapter.reader.ConnectionListener;
import org.autoid.pose.adapter.reader.ConnectionStatus;
import org.autoid.pose.adapter.reader.ReaderException;
import org.autoid.pose.adapter.reader.TagListener;
import org.autoid.pose.adapter.reader.TagRead;
import org.autoid.pose.adapter.reader.TagReader;

import java.time.Instant;
import java.util.Optional;
import java.util.Set;

/**
 * The station's reader, stamped with when each read was <em>asked for</em> (issue 13). A read takes
 * place between the request and the reply — an inventory round on a real reader takes tens of
 * milliseconds — so a box whose marker was first seen in a frame captured before the request was on
 * the table during the read: had it a tag in range, the read holds it. The reply's time would leave
 * that unknown for a guessed lag; the request's time is the safe side of the read, whatever the reader.
 */
final class StampedReader implements TagReader {
    private final TagReader reader;
    private volatile Instant lastRequest;

    StampedReader(TagReader reader) {
        this.reader = reader;
    }

    /** When the latest read was asked for (on the poller's thread, read right after {@link #read()} returns); null before the first. */
    Instant lastRequest() {
        return lastRequest;
    }

    @Override
    public Set<TagRead> read() throws ReaderException {
        lastRequest = Instant.now();
        return reader.read();
    }

    @Override public void addTagListener(TagListener l) { reader.addTagListener(l); }
    @Override public void removeTagListener(TagListener l) { reader.removeTagListener(l); }
    @Override public void addConnectionListener(ConnectionListener l) { reader.addConnectionListener(l); }
    @Override public void removeConnectionListener(ConnectionListener l) { reader.removeConnectionListener(l); }
    @Override public ConnectionStatus status() { return reader.status(); }
    @Override public Optional<String> lastReply() { return reader.lastReply(); }
    @Override public void close() { reader.close(); }
}

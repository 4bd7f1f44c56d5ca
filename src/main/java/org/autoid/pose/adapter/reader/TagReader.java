package org.autoid.pose.adapter.reader;

import java.util.Set;

/**
 * An RFID reader as the station sees it: "which EPCs are in the field now", plus tags the
 * reader reports on its own, plus the state of the connection. Implementations: BRI
 * ({@link BriReader}) and LLRP over TCP 5084 ({@code llrp.LlrpReader}).
 */
public interface TagReader extends AutoCloseable {

    /**
     * Reads the field once. Connects (or reconnects, respecting the back-off) when needed.
     *
     * @return the EPCs in the field, one entry per EPC and antenna that saw it (empty when there is no tag)
     * @throws ReaderException when this read failed; the reader stays usable, call again later
     */
    Set<TagRead> read() throws ReaderException;

    /** Listener for asynchronous tag reports; called on the thread that is talking to the reader. */
    void addTagListener(TagListener listener);

    void removeTagListener(TagListener listener);

    void addConnectionListener(ConnectionListener listener);

    void removeConnectionListener(ConnectionListener listener);

    ConnectionStatus status();

    /**
     * The reader's last reply to a field read, as it came over the link (for the teaching view:
     * the first step of the paper's §5.2); empty before the first read or where the transport
     * has no text form.
     */
    default java.util.Optional<String> lastReply() { return java.util.Optional.empty(); }

    /** Closes the link; idempotent. */
    @Override
    void close();
}

package org.autoid.pose.adapter.reader.llrp;

import org.autoid.pose.adapter.reader.ReaderException;

/**
 * The reader sent bytes that are not an LLRP frame (bad version, a length field out of
 * range, a truncated or undecodable message) or broke the protocol. The frame boundaries can
 * no longer be trusted, so the link is always dropped and reconnected.
 */
public final class LlrpProtocolException extends ReaderException {
    public LlrpProtocolException(String message) {
        super(message, true);
    }

    public LlrpProtocolException(String message, Throwable cause) {
        super(message, true, cause);
    }
}

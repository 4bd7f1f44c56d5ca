package org.autoid.pose.adapter.reader;

/**
 * The reply broke BRI's framing (line over 255 characters, non-ASCII bytes, no {@code OK>} in
 * time, a half line, an unexpected line); the reply was discarded.
 */
public final class BriProtocolException extends ReaderException {
    public BriProtocolException(String message, boolean linkLost) {
        super(message, linkLost);
    }
}

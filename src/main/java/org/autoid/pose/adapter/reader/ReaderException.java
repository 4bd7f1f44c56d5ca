package org.autoid.pose.adapter.reader;

import java.io.IOException;

/** A read or command failed. {@link #linkLost()} says whether the link had to be dropped. */
public class ReaderException extends IOException {
    private final boolean linkLost;

    public ReaderException(String message, boolean linkLost) {
        super(message);
        this.linkLost = linkLost;
    }

    public ReaderException(String message, boolean linkLost, Throwable cause) {
        super(message, cause);
        this.linkLost = linkLost;
    }

    public boolean linkLost() {
        return linkLost;
    }
}

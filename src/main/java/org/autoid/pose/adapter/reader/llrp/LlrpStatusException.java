package org.autoid.pose.adapter.reader.llrp;

import org.autoid.pose.adapter.reader.ReaderException;

/** The reader answered a request with an error {@code LLRPStatus} (or an {@code ERROR_MESSAGE}). */
public final class LlrpStatusException extends ReaderException {
    private final String statusCode;

    public LlrpStatusException(String request, String statusCode, String description) {
        super(request + " failed: " + statusCode + (description.isEmpty() ? "" : " (" + description + ")"), false);
        this.statusCode = statusCode;
    }

    /** The LLRP status code name, e.g. {@code M_ParameterError}, {@code R_DeviceError}. */
    public String statusCode() {
        return statusCode;
    }
}

package org.autoid.pose.adapter.pml;

import org.autoid.pose.core.autoid.pml.PmlException;

/** A PML document that could not be fetched: I/O, HTTP status, timeout, refused redirect. */
public class PmlFetchException extends PmlException {
    public PmlFetchException(String source, String problem) { super(source, problem); }
    public PmlFetchException(String source, String problem, Throwable cause) { super(source, problem, cause); }
}

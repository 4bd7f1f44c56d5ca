package org.autoid.pose.core.autoid.pml;

/** A PML document that could not be fetched, parsed or read; the message names the source. */
public class PmlException extends RuntimeException {
    private final String source;

    public PmlException(String source, String problem) {
        this(source, problem, null);
    }

    public PmlException(String source, String problem, Throwable cause) {
        super("PML " + source + ": " + problem, cause);
        this.source = source;
    }

    /** The file or URL. */
    public String source() { return source; }
}

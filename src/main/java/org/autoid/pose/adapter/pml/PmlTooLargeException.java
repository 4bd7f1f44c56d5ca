package org.autoid.pose.adapter.pml;

/** A PML answer over the size cap; reading stopped at the cap. */
public final class PmlTooLargeException extends PmlFetchException {
    public PmlTooLargeException(String source, long maxBytes) {
        super(source, "larger than the cap of " + maxBytes + " bytes; reading stopped");
    }
}

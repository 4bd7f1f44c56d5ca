package org.autoid.pose.adapter.pml;

import org.autoid.pose.core.autoid.pml.PmlException;

/** A PML document that is not well-formed, not PML, or carries a refused DTD. */
public final class PmlSyntaxException extends PmlException {
    public PmlSyntaxException(String source, String problem, Throwable cause) { super(source, problem, cause); }
}

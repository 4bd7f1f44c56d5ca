package org.autoid.pose.adapter.ons;

import org.autoid.pose.core.autoid.Epc;

/** Any other DNS failure: SERVFAIL, REFUSED, a network error. */
public final class OnsServerException extends OnsException {
    public OnsServerException(Epc epc, String domain, String problem, Throwable cause) { super(epc, domain, problem, cause); }
}

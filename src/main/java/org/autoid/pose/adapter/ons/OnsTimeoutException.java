package org.autoid.pose.adapter.ons;

import org.autoid.pose.core.autoid.Epc;

/** The ONS server did not answer in time. */
public final class OnsTimeoutException extends OnsException {
    public OnsTimeoutException(Epc epc, String domain, String problem, Throwable cause) { super(epc, domain, problem, cause); }
}

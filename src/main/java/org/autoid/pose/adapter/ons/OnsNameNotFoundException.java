package org.autoid.pose.adapter.ons;

import org.autoid.pose.core.autoid.Epc;

/** The ONS server answered NXDOMAIN: no such name. */
public final class OnsNameNotFoundException extends OnsException {
    public OnsNameNotFoundException(Epc epc, String domain, String problem, Throwable cause) { super(epc, domain, problem, cause); }
}

package org.autoid.pose.adapter.ons;

import org.autoid.pose.core.autoid.Epc;

/** A selected NAPTR record has a malformed regexp or yields no valid URI. */
public final class OnsMalformedRecordException extends OnsException {
    public OnsMalformedRecordException(Epc epc, String domain, String problem, Throwable cause) { super(epc, domain, problem, cause); }
}

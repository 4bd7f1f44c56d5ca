package org.autoid.pose.adapter.ons;

import org.autoid.pose.core.autoid.Epc;

/** The name exists but no NAPTR record has flags u and the asked-for service (or the regexps do not apply). */
public final class OnsNoMatchingRecordException extends OnsException {
    public OnsNoMatchingRecordException(Epc epc, String domain, String problem, Throwable cause) { super(epc, domain, problem, cause); }
}

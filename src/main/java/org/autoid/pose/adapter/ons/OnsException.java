package org.autoid.pose.adapter.ons;

import org.autoid.pose.core.autoid.Epc;

/** An ONS lookup that gave no URL; the message names the EPC and the domain (autoid.md: never a guess). */
public class OnsException extends RuntimeException {
    private final String epc;
    private final String domain;

    public OnsException(Epc epc, String domain, String problem, Throwable cause) {
        super("ONS lookup of " + epc.toPureUri() + " (" + domain + "): " + problem, cause);
        this.epc = epc.toPureUri();
        this.domain = domain;
    }

    /** Pure-identity URI of the EPC looked up. */
    public String epc() { return epc; }

    /** The ONS domain queried (or the table key tried). */
    public String domain() { return domain; }
}

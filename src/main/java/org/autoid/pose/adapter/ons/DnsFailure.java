package org.autoid.pose.adapter.ons;

/** A failed NAPTR query, before it is tied to an EPC; {@link DnsOnsResolver} maps it to an {@link OnsException}. */
final class DnsFailure extends RuntimeException {
    enum Kind { TIMEOUT, NXDOMAIN, SERVER }

    final Kind kind;

    DnsFailure(Kind kind, String message, Throwable cause) {
        super(message, cause);
        this.kind = kind;
    }
}

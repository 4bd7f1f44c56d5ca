package org.autoid.pose.core.autoid;

import java.util.Objects;

/** One DNS NAPTR record (RFC 3403) as ONS 1.0.1 uses it, with the TTL it was served with. */
public record NaptrRecord(int order, int preference, String flags, String service, String regexp,
                          String replacement, long ttlSeconds) {
    public NaptrRecord {
        Objects.requireNonNull(flags, "flags");
        Objects.requireNonNull(service, "service");
        Objects.requireNonNull(regexp, "regexp");
        Objects.requireNonNull(replacement, "replacement");
    }

    /** ONS 1.0.1 §6: a terminal record whose regexp yields a URI has flag {@code u} (case-insensitive, RFC 3404). */
    public boolean isTerminalUri() { return flags.equalsIgnoreCase("u"); }
}

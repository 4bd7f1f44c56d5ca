package org.autoid.pose.core.autoid;

import java.util.Comparator;
import java.util.List;

/**
 * Which NAPTR records answer an ONS question (ONS 1.0.1 §6): flags {@code u}, the asked-for
 * service (e.g. {@code EPC+pml}), ordered by order then preference (RFC 3403 §4.1).
 */
public final class NaptrSelection {
    /** ONS 1.0.1 service for the PML server. */
    public static final String PML_SERVICE = "EPC+pml";

    private NaptrSelection() {}

    public static List<NaptrRecord> select(List<NaptrRecord> records, String service) {
        return records.stream()
                .filter(NaptrRecord::isTerminalUri)
                .filter(r -> r.service().equalsIgnoreCase(service))
                .sorted(Comparator.comparingInt(NaptrRecord::order).thenComparingInt(NaptrRecord::preference))
                .toList();
    }
}

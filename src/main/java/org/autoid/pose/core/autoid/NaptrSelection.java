package org.autoid.pose.core.autoid;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;

/**
 * Which NAPTR records answer an ONS question (ONS 1.0.1 §6): flags {@code u}, the asked-for
 * service (e.g. {@code EPC+pml}), ordered by order then preference (RFC 3403 §4.1).
 */
public final class NaptrSelection {
    /** ONS 1.0.1 service for the PML server. */
    public static final String PML_SERVICE = "EPC+pml";

    private static final Comparator<NaptrRecord> RFC_3403_ORDER =
            Comparator.comparingInt(NaptrRecord::order).thenComparingInt(NaptrRecord::preference);

    /**
     * One served record and what the selection made of it: {@code rank} 1 is the record used first,
     * 2 the next one tried, ...; 0 for a record not selected, with {@code reason} saying why.
     */
    public record Verdict(NaptrRecord record, int rank, String reason) {
        public boolean selected() { return rank > 0; }
    }

    private NaptrSelection() {}

    public static List<NaptrRecord> select(List<NaptrRecord> records, String service) {
        return records.stream()
                .filter(NaptrRecord::isTerminalUri)
                .filter(r -> r.service().equalsIgnoreCase(service))
                .sorted(RFC_3403_ORDER)
                .toList();
    }

    /** Every record in the order served, with the rule that kept or dropped it (the teaching view shows these). */
    public static List<Verdict> explain(List<NaptrRecord> records, String service) {
        List<NaptrRecord> chosen = select(records, service);
        List<Verdict> out = new ArrayList<>();
        for (NaptrRecord r : records) {
            int rank = chosen.indexOf(r) + 1;
            String reason;
            if (!r.isTerminalUri()) reason = "flags \"" + r.flags() + "\", not \"u\" (not a terminal URI record)";
            else if (!r.service().equalsIgnoreCase(service)) reason = "service " + r.service() + ", not " + service;
            else if (rank == 1) reason = "taken: flags \"u\", service " + service + ", lowest order " + r.order()
                    + " and preference " + r.preference();
            else reason = "kept as fallback #" + rank + " (order " + r.order() + ", preference " + r.preference()
                    + " after the first)";
            out.add(new Verdict(r, rank, reason));
        }
        return List.copyOf(out);
    }
}

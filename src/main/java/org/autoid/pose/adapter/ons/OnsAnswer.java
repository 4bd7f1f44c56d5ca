package org.autoid.pose.adapter.ons;

import org.autoid.pose.core.autoid.NaptrSelection;

import java.net.URI;
import java.util.List;
import java.util.Optional;

/**
 * An ONS lookup with its evidence, for the teaching view: the domain asked, where the answer came
 * from (the DNS server, the static table), every record served with what the selection made of it,
 * and the URLs, or the failure. A failed lookup still carries the records that were served.
 */
public record OnsAnswer(String domain, String source, List<NaptrSelection.Verdict> records, List<URI> urls,
                        Optional<OnsException> failure) {
    public OnsAnswer {
        records = List.copyOf(records);
        urls = List.copyOf(urls);
    }

    public boolean ok() { return failure.isEmpty(); }
}

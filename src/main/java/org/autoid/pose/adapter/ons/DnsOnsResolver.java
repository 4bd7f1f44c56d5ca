package org.autoid.pose.adapter.ons;

import org.autoid.pose.core.autoid.Epc;
import org.autoid.pose.core.autoid.NaptrRecord;
import org.autoid.pose.core.autoid.NaptrRegexp;
import org.autoid.pose.core.autoid.NaptrSelection;
import org.autoid.pose.core.autoid.OnsName;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

import java.net.URI;
import java.net.URISyntaxException;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.CompletionException;

/**
 * ONS 1.0.1 over DNS: the EPC's ONS domain, its NAPTR records, those with flags {@code u} and the
 * service asked for, in order/preference order, each regexp applied to the EPC's pure-identity
 * URI (the application-unique string). Any selected record with a malformed regexp fails the
 * whole lookup: a partial answer would be a guess.
 */
final class DnsOnsResolver implements OnsResolver {
    private static final Logger LOG = LoggerFactory.getLogger(DnsOnsResolver.class);
    private final NaptrQuery query;
    private final String root;

    DnsOnsResolver(NaptrQuery query, String root) {
        this.query = query;
        this.root = OnsName.normalizeRoot(root);
    }

    @Override
    public CompletableFuture<List<URI>> resolveAsync(Epc epc, String service) {
        String domain = OnsName.of(epc, root);
        return query.query(domain).handle((records, error) -> {
            if (error != null) throw new CompletionException(mapFailure(epc, domain, error));
            return urls(epc, domain, service, records);
        });
    }

    @Override
    public OnsAnswer explain(Epc epc, String service) {
        String domain = OnsName.of(epc, root);
        List<NaptrRecord> records;
        try {
            records = query.query(domain).join();
        } catch (CompletionException | java.util.concurrent.CancellationException e) {
            return new OnsAnswer(domain, "DNS", List.of(), List.of(), Optional.of(mapFailure(epc, domain, e)));
        }
        List<NaptrSelection.Verdict> verdicts = NaptrSelection.explain(records, service);
        try {
            return new OnsAnswer(domain, "DNS", verdicts, urls(epc, domain, service, records), Optional.empty());
        } catch (OnsException e) {
            return new OnsAnswer(domain, "DNS", verdicts, List.of(), Optional.of(e));
        }
    }

    private static OnsException mapFailure(Epc epc, String domain, Throwable error) {
        Throwable e = error instanceof CompletionException && error.getCause() != null ? error.getCause() : error;
        if (e instanceof DnsFailure f) {
            return switch (f.kind) {
                case TIMEOUT -> new OnsTimeoutException(epc, domain, f.getMessage(), f);
                case NXDOMAIN -> new OnsNameNotFoundException(epc, domain, "no such domain (" + f.getMessage() + ")", f);
                case SERVER -> new OnsServerException(epc, domain, f.getMessage(), f);
            };
        }
        return new OnsServerException(epc, domain, String.valueOf(e), e);
    }

    static List<URI> urls(Epc epc, String domain, String service, List<NaptrRecord> records) {
        List<NaptrRecord> chosen = NaptrSelection.select(records, service);
        if (chosen.isEmpty()) {
            throw new OnsNoMatchingRecordException(epc, domain, "no NAPTR record with flags \"u\" and service \""
                    + service + "\" (" + records.size() + " NAPTR record(s) in the answer)", null);
        }
        String aus = epc.toPureUri();
        List<URI> out = new ArrayList<>();
        for (NaptrRecord r : chosen) {
            Optional<String> url;
            try {
                url = NaptrRegexp.parse(r.regexp()).apply(aus);
            } catch (IllegalArgumentException e) {
                throw new OnsMalformedRecordException(epc, domain, "malformed regexp \"" + r.regexp() + "\" in record (order "
                        + r.order() + ", preference " + r.preference() + "): " + e.getMessage(), e);
            }
            if (url.isEmpty()) {
                LOG.debug("regexp {} does not match {}; record skipped (RFC 3402)", r.regexp(), aus);
                continue;
            }
            out.add(absoluteUri(epc, domain, r, url.get()));
        }
        if (out.isEmpty()) {
            throw new OnsNoMatchingRecordException(epc, domain, "no regexp of the " + chosen.size()
                    + " \"" + service + "\" record(s) matches " + aus, null);
        }
        return List.copyOf(out);
    }

    private static URI absoluteUri(Epc epc, String domain, NaptrRecord r, String text) {
        try {
            URI u = new URI(text);
            if (!u.isAbsolute()) throw new URISyntaxException(text, "not an absolute URI");
            return u;
        } catch (URISyntaxException e) {
            throw new OnsMalformedRecordException(epc, domain, "regexp \"" + r.regexp() + "\" yields \"" + text
                    + "\", not a URL: " + e.getMessage(), e);
        }
    }
}

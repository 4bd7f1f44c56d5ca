package org.autoid.pose.adapter.ons;

import org.autoid.pose.core.autoid.NaptrRecord;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;
import org.xbill.DNS.DClass;
import org.xbill.DNS.Message;
import org.xbill.DNS.NAPTRRecord;
import org.xbill.DNS.Name;
import org.xbill.DNS.Rcode;
import org.xbill.DNS.Record;
import org.xbill.DNS.Section;
import org.xbill.DNS.SimpleResolver;
import org.xbill.DNS.TextParseException;
import org.xbill.DNS.Type;

import java.net.InetSocketAddress;
import java.net.SocketTimeoutException;
import java.time.Duration;
import java.util.List;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.CompletionException;
import java.util.concurrent.TimeoutException;

/** NAPTR over dnsjava's {@link SimpleResolver} against one configured server:port. */
final class DnsNaptrQuery implements NaptrQuery {
    private static final Logger LOG = LoggerFactory.getLogger(DnsNaptrQuery.class);
    private final SimpleResolver resolver;
    private final InetSocketAddress server;
    private final Duration timeout;

    DnsNaptrQuery(InetSocketAddress server, Duration timeout) {
        this.server = server;
        this.timeout = timeout;
        this.resolver = new SimpleResolver(server);
        resolver.setTimeout(timeout);
    }

    @Override
    public CompletableFuture<List<NaptrRecord>> query(String domain) {
        Name name;
        try {
            name = Name.fromString(domain, Name.root);
        } catch (TextParseException e) {
            return CompletableFuture.failedFuture(new DnsFailure(DnsFailure.Kind.SERVER, "not a valid DNS name: " + e.getMessage(), e));
        }
        Message query = Message.newQuery(Record.newRecord(name, Type.NAPTR, DClass.IN));
        LOG.debug("NAPTR {} via {}", name, server);
        return resolver.sendAsync(query).toCompletableFuture()
                .handle((answer, error) -> {
                    if (error != null) throw failure(error);
                    return records(name, answer);
                });
    }

    private List<NaptrRecord> records(Name name, Message answer) {
        int rcode = answer.getRcode();
        if (rcode == Rcode.NXDOMAIN) throw new DnsFailure(DnsFailure.Kind.NXDOMAIN, "NXDOMAIN from " + hostPort(), null);
        if (rcode != Rcode.NOERROR) {
            throw new DnsFailure(DnsFailure.Kind.SERVER, "DNS server " + hostPort() + " answered " + Rcode.string(rcode), null);
        }
        return answer.getSection(Section.ANSWER).stream()
                .filter(r -> r instanceof NAPTRRecord && r.getName().equals(name))
                .map(r -> (NAPTRRecord) r)
                .map(r -> new NaptrRecord(r.getOrder(), r.getPreference(), unescape(r.getFlags()), unescape(r.getService()), unescape(r.getRegexp()),
                        r.getReplacement().toString(), r.getTTL()))
                .toList();
    }

    /**
     * dnsjava hands character-strings back in presentation form (RFC 1035 §5.1: {@code \\} for a
     * backslash, {@code \DDD} for other bytes); the regexp needs the raw text, e.g. {@code \1}.
     */
    static String unescape(String s) {
        StringBuilder b = new StringBuilder(s.length());
        for (int i = 0; i < s.length(); i++) {
            char c = s.charAt(i);
            if (c == '\\' && i + 1 < s.length()) {
                if (i + 3 < s.length() && s.substring(i + 1, i + 4).chars().allMatch(Character::isDigit)) {
                    b.append((char) Integer.parseInt(s.substring(i + 1, i + 4)));
                    i += 3;
                } else {
                    b.append(s.charAt(++i));
                }
            } else {
                b.append(c);
            }
        }
        return b.toString();
    }

    private DnsFailure failure(Throwable error) {
        Throwable e = error instanceof CompletionException && error.getCause() != null ? error.getCause() : error;
        for (Throwable t = e; t != null; t = t.getCause()) {
            if (t instanceof java.net.PortUnreachableException) {
                return new DnsFailure(DnsFailure.Kind.SERVER, "no DNS server listening on " + hostPort() + " (port unreachable)", e);
            }
            if (t instanceof SocketTimeoutException || t instanceof TimeoutException) {
                return new DnsFailure(DnsFailure.Kind.TIMEOUT, "no answer from " + hostPort() + " within " + timeout.toMillis() + " ms", e);
            }
        }
        return new DnsFailure(DnsFailure.Kind.SERVER, "query to " + hostPort() + " failed: " + e, e);
    }

    private String hostPort() { return server.getHostString() + ":" + server.getPort(); }
}

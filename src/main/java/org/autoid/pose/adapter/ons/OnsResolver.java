package org.autoid.pose.adapter.ons;

import org.autoid.pose.core.autoid.Epc;
import org.autoid.pose.core.autoid.NaptrSelection;

import java.net.InetSocketAddress;
import java.net.URI;
import java.time.Clock;
import java.time.Duration;
import java.util.List;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.CompletionException;

/**
 * EPC → the URLs of its service (ONS 1.0.1), best first. Two implementations: DNS NAPTR through
 * dnsjava ({@link #dns}) and the embedded static table ({@link StaticOnsTable}). Failures are
 * {@link OnsException} subclasses naming the EPC and the domain.
 */
public interface OnsResolver {
    Duration DEFAULT_TIMEOUT = Duration.ofSeconds(3);

    /** The URLs for {@code service} (e.g. {@code EPC+pml}) in order, never empty. */
    CompletableFuture<List<URI>> resolveAsync(Epc epc, String service);

    /** Synchronous {@link #resolveAsync}; throws the {@link OnsException} directly. */
    default List<URI> resolve(Epc epc, String service) {
        try {
            return resolveAsync(epc, service).join();
        } catch (CompletionException e) {
            if (e.getCause() instanceof RuntimeException r) throw r;
            throw e;
        }
    }

    /**
     * The lookup with its evidence (domain, records served, which were taken and why); never throws
     * for a lookup failure, which is in {@link OnsAnswer#failure()}. Resolvers that cannot show their
     * records answer with the URLs alone.
     */
    default OnsAnswer explain(Epc epc, String service) {
        String domain = org.autoid.pose.core.autoid.OnsName.of(epc, org.autoid.pose.core.autoid.OnsName.DEFAULT_ROOT);
        try {
            return new OnsAnswer(domain, getClass().getSimpleName(), List.of(), resolve(epc, service), java.util.Optional.empty());
        } catch (OnsException e) {
            return new OnsAnswer(e.domain(), getClass().getSimpleName(), List.of(), List.of(), java.util.Optional.of(e));
        }
    }

    /** The PML server's URLs ({@code EPC+pml}). */
    default List<URI> resolve(Epc epc) {
        return resolve(epc, NaptrSelection.PML_SERVICE);
    }

    /** ONS over DNS: NAPTR queries to {@code server} with the given timeout, cached for their TTL. */
    static OnsResolver dns(InetSocketAddress server, Duration timeout, String root) {
        return dns(server, timeout, root, Clock.systemUTC());
    }

    /** As {@link #dns(InetSocketAddress, Duration, String)}, with the clock the cache reads TTLs against. */
    static OnsResolver dns(InetSocketAddress server, Duration timeout, String root, Clock clock) {
        return new DnsOnsResolver(new CachingNaptrQuery(new DnsNaptrQuery(server, timeout), clock), root);
    }

    /** {@code host:port} (port 53 if omitted; {@code [v6]:port} for IPv6 literals). */
    static InetSocketAddress parseServer(String hostPort) {
        String s = hostPort.trim();
        String host = s;
        int port = 53;
        int colon = s.lastIndexOf(':');
        if (s.startsWith("[")) {
            int close = s.indexOf(']');
            if (close < 0) throw new IllegalArgumentException("bad server '" + hostPort + "'");
            host = s.substring(1, close);
            if (close + 1 < s.length()) {
                if (s.charAt(close + 1) != ':') throw new IllegalArgumentException("bad server '" + hostPort + "'");
                port = parsePort(s.substring(close + 2), hostPort);
            }
        } else if (colon >= 0 && s.indexOf(':') == colon) {
            host = s.substring(0, colon);
            port = parsePort(s.substring(colon + 1), hostPort);
        }
        if (host.isEmpty()) throw new IllegalArgumentException("bad server '" + hostPort + "': no host");
        return new InetSocketAddress(host, port);
    }

    private static int parsePort(String p, String whole) {
        try {
            int port = Integer.parseInt(p);
            if (port < 1 || port > 65535) throw new NumberFormatException();
            return port;
        } catch (NumberFormatException e) {
            throw new IllegalArgumentException("bad server '" + whole + "': port must be 1..65535");
        }
    }
}

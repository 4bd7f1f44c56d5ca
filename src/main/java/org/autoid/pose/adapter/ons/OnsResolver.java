package org.autoid.pose.adapter.ons;

import org.autoid.pose.core.autoid.Epc;
import org.autoid.pose.core.autoid.NaptrSelection;

import org.autoid.pose.adapter.net.HostPort;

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
        return HostPort.parse(hostPort, 53).socketAddress();
    }
}

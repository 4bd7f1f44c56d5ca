package org.autoid.pose.adapter.ons;

import org.autoid.pose.core.autoid.Epc;
import org.autoid.pose.core.autoid.NaptrRecord;
import org.autoid.pose.testing.Dnsmasq;
import org.junit.jupiter.api.Test;

import java.net.URI;
import java.time.Clock;
import java.time.Duration;
import java.time.Instant;
import java.time.ZoneOffset;
import java.util.List;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.atomic.AtomicInteger;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

class CachingNaptrQueryTest {
    /** A clock the test moves by hand. */
    static final class ManualClock extends Clock {
        Instant now = Instant.parse("2026-01-01T00:00:00Z");
        @Override public ZoneOffset getZone() { return ZoneOffset.UTC; }
        @Override public Clock withZone(java.time.ZoneId zone) { return this; }
        @Override public Instant instant() { return now; }
        void advance(Duration d) { now = now.plus(d); }
    }

    static NaptrRecord rec(long ttl) { return new NaptrRecord(1, 1, "u", "EPC+pml", "!^.*$!http://x/!", ".", ttl); }

    @Test
    void answersAreKeptForTheSmallestTtl() {
        AtomicInteger calls = new AtomicInteger();
        ManualClock clock = new ManualClock();
        CachingNaptrQuery cache = new CachingNaptrQuery(d -> {
            calls.incrementAndGet();
            return CompletableFuture.completedFuture(List.of(rec(300), rec(60)));
        }, clock);
        cache.query("a.test").join();
        cache.query("A.test").join();
        assertThat(calls).hasValue(1);
        clock.advance(Duration.ofSeconds(59));
        cache.query("a.test").join();
        assertThat(calls).hasValue(1);
        clock.advance(Duration.ofSeconds(2));
        cache.query("a.test").join();
        assertThat(calls).hasValue(2);
        cache.query("b.test").join();
        assertThat(calls).hasValue(3);
    }

    @Test
    void failuresAndEmptyAnswersAreNotCached() {
        AtomicInteger calls = new AtomicInteger();
        CachingNaptrQuery failing = new CachingNaptrQuery(d -> {
            calls.incrementAndGet();
            return CompletableFuture.failedFuture(new DnsFailure(DnsFailure.Kind.TIMEOUT, "t", null));
        }, new ManualClock());
        assertThatThrownBy(() -> failing.query("a.test").join());
        assertThatThrownBy(() -> failing.query("a.test").join());
        assertThat(calls).hasValue(2);
        CachingNaptrQuery empty = new CachingNaptrQuery(d -> {
            calls.incrementAndGet();
            return CompletableFuture.completedFuture(List.of());
        }, new ManualClock());
        empty.query("a.test").join();
        empty.query("a.test").join();
        assertThat(calls).hasValue(4);
    }

    @Test
    void realResolverAnswersFromCacheAfterTheServerIsGoneUntilTheTtlRunsOut() throws Exception {
        ManualClock clock = new ManualClock();
        Dnsmasq dns = Dnsmasq.start("onsepc.com", 30,
                List.of("12345.95100000.gid.id.onsepc.com,0,0,u,EPC+pml,!^.*$!http://127.0.0.1/box.pml!"));
        OnsResolver r;
        Epc epc = Epc.parse("urn:epc:id:gid:95100000.12345.1");
        try {
            r = OnsResolver.dns(dns.address(), Duration.ofMillis(300), "onsepc.com", clock);
            assertThat(r.resolve(epc)).containsExactly(URI.create("http://127.0.0.1/box.pml"));
        } finally {
            dns.close();
        }
        clock.advance(Duration.ofSeconds(29));
        // same class, other serial: one cached answer per EPC class
        assertThat(r.resolve(Epc.parse("urn:epc:id:gid:95100000.12345.77"))).containsExactly(URI.create("http://127.0.0.1/box.pml"));
        clock.advance(Duration.ofSeconds(2));
        assertThatThrownBy(() -> r.resolve(epc)).isInstanceOf(OnsException.class);
    }
}

package org.autoid.pose.adapter.ons;

import org.autoid.pose.core.autoid.Epc;
import org.autoid.pose.core.autoid.NaptrRecord;
import org.autoid.pose.testing.Dnsmasq;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

import java.net.URI;
import java.time.Duration;
import java.util.List;
import java.util.concurrent.CompletableFuture;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

/** The real resolver (dnsjava) against a real DNS server (dnsmasq) on loopback. */
class DnsOnsResolverTest {
    static final String BOX = "12345.95100000.gid.id.onsepc.com";
    static Dnsmasq dns;
    static OnsResolver resolver;

    @BeforeAll
    static void start() throws Exception {
        dns = Dnsmasq.start("onsepc.com", 120, List.of(
                BOX + ",20,10,u,EPC+pml,!^.*$!http://127.0.0.1/third.pml!",
                BOX + ",10,20,u,EPC+pml,!^.*$!http://127.0.0.1/second.pml!",
                BOX + ",10,10,U,EPC+pml,!^.*$!http://127.0.0.1/first.pml!",
                BOX + ",1,1,s,EPC+pml,!^.*$!http://127.0.0.1/not-terminal.pml!",
                BOX + ",1,1,u,EPC+html,!^.*$!http://127.0.0.1/page.html!",
                "777.95100000.gid.id.onsepc.com,10,10,u,EPC+pml,!^(.*$!http://127.0.0.1/x.pml!",
                "888.95100000.gid.id.onsepc.com,10,10,u,EPC+html,!^.*$!http://127.0.0.1/only.html!",
                "000024.0614141.sgtin.id.onsepc.com,10,10,u,EPC+pml,"
                        + "!^urn:epc:id:sgtin:([0-9]+)\\.([0-9]+)\\.([0-9]+)$!http://127.0.0.1/\\1/\\2/\\3.pml!"));
        resolver = OnsResolver.dns(dns.address(), Duration.ofSeconds(2), "onsepc.com");
    }

    @AfterAll
    static void stop() throws Exception {
        if (dns != null) dns.close();
    }

    @Test
    void keepsUFlagAndServiceInOrderThenPreference() {
        List<URI> urls = resolver.resolve(Epc.parse("urn:epc:id:gid:95100000.12345.1"));
        assertThat(urls).containsExactly(URI.create("http://127.0.0.1/first.pml"),
                URI.create("http://127.0.0.1/second.pml"), URI.create("http://127.0.0.1/third.pml"));
        assertThat(resolver.resolve(Epc.parse("H355AB1C60003039000000001"), "EPC+html"))
                .containsExactly(URI.create("http://127.0.0.1/page.html"));
    }

    @Test
    void explainShowsEveryServedRecordAndWhyItWasTakenOrDropped() {
        OnsAnswer a = resolver.explain(Epc.parse("urn:epc:id:gid:95100000.12345.1"), "EPC+pml");
        assertThat(a.ok()).isTrue();
        assertThat(a.domain()).isEqualTo(BOX);
        assertThat(a.records()).hasSize(5);
        assertThat(a.urls()).first().isEqualTo(URI.create("http://127.0.0.1/first.pml"));
        var byUrl = new java.util.HashMap<String, org.autoid.pose.core.autoid.NaptrSelection.Verdict>();
        for (var v : a.records()) byUrl.put(v.record().regexp().replaceAll(".*/", "").replace("!", ""), v);
        assertThat(byUrl.get("first.pml").rank()).isEqualTo(1);
        assertThat(byUrl.get("first.pml").reason()).startsWith("taken");
        assertThat(byUrl.get("second.pml").rank()).isEqualTo(2);
        assertThat(byUrl.get("third.pml").rank()).isEqualTo(3);
        assertThat(byUrl.get("not-terminal.pml").selected()).isFalse();
        assertThat(byUrl.get("not-terminal.pml").reason()).contains("flags \"s\"");
        assertThat(byUrl.get("page.html").selected()).isFalse();
        assertThat(byUrl.get("page.html").reason()).contains("service EPC+html");
    }

    @Test
    void explainCarriesTheFailureAndTheRecordsServed() {
        OnsAnswer none = resolver.explain(Epc.parse("urn:epc:id:gid:95100000.888.1"), "EPC+pml");
        assertThat(none.ok()).isFalse();
        assertThat(none.records()).hasSize(1);
        assertThat(none.failure().get()).isInstanceOf(OnsNoMatchingRecordException.class);
        OnsAnswer nx = resolver.explain(Epc.parse("urn:epc:id:gid:95100000.999.1"), "EPC+pml");
        assertThat(nx.failure().get()).isInstanceOf(OnsNameNotFoundException.class);
        assertThat(nx.records()).isEmpty();
    }

    @Test
    void asyncGivesTheSameAnswer() {
        CompletableFuture<List<URI>> f = resolver.resolveAsync(Epc.parse("urn:epc:id:gid:95100000.12345.2"), "EPC+pml");
        assertThat(f.join()).hasSize(3).first().isEqualTo(URI.create("http://127.0.0.1/first.pml"));
    }

    @Test
    void regexpBackReferencesUseTheEpc() {
        assertThat(resolver.resolve(Epc.parse("urn:epc:id:sgtin:0614141.000024.400")))
                .containsExactly(URI.create("http://127.0.0.1/0614141/000024/400.pml"));
    }

    @Test
    void nxdomain() {
        assertThatThrownBy(() -> resolver.resolve(Epc.parse("urn:epc:id:gid:95100000.999.1")))
                .isInstanceOf(OnsNameNotFoundException.class)
                .hasMessageContaining("urn:epc:id:gid:95100000.999.1")
                .hasMessageContaining("999.95100000.gid.id.onsepc.com")
                .hasMessageContaining("no such domain");
    }

    @Test
    void noMatchingService() {
        assertThatThrownBy(() -> resolver.resolve(Epc.parse("urn:epc:id:gid:95100000.888.1")))
                .isInstanceOf(OnsNoMatchingRecordException.class)
                .hasMessageContaining("888.95100000.gid.id.onsepc.com")
                .hasMessageContaining("EPC+pml").hasMessageContaining("1 NAPTR record(s)");
        assertThatThrownBy(() -> resolver.resolve(Epc.parse("urn:epc:id:gid:95100000.12345.1"), "EPC+epcis"))
                .isInstanceOf(OnsNoMatchingRecordException.class);
    }

    @Test
    void malformedRegexp() {
        assertThatThrownBy(() -> resolver.resolve(Epc.parse("urn:epc:id:gid:95100000.777.1")))
                .isInstanceOf(OnsMalformedRecordException.class)
                .hasMessageContaining("urn:epc:id:gid:95100000.777.1")
                .hasMessageContaining("777.95100000.gid.id.onsepc.com")
                .hasMessageContaining("!^(.*$!http://127.0.0.1/x.pml!");
    }

    @Test
    void recordsCarryTheServersTtl() {
        List<NaptrRecord> records = new DnsNaptrQuery(dns.address(), Duration.ofSeconds(2)).query(BOX).join();
        assertThat(records).hasSize(5).allSatisfy(r -> assertThat(r.ttlSeconds()).isEqualTo(120));
    }

    @Test
    void otherRootIsNotServedHere() {
        OnsResolver other = OnsResolver.dns(dns.address(), Duration.ofSeconds(2), "ons.example.test");
        assertThatThrownBy(() -> other.resolve(Epc.parse("urn:epc:id:gid:95100000.12345.1")))
                .isInstanceOf(OnsServerException.class).hasMessageContaining("REFUSED")
                .hasMessageContaining("12345.95100000.gid.id.ons.example.test");
    }
}

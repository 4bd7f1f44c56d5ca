package org.autoid.pose.station;

import com.sun.net.httpserver.HttpServer;
import org.autoid.pose.adapter.ons.OnsResolver;
import org.autoid.pose.adapter.ons.StaticOnsTable;
import org.autoid.pose.adapter.pml.PmlClient;
import org.autoid.pose.core.autoid.Epc;
import org.autoid.pose.station.AutoIdChain.Outcome;
import org.autoid.pose.station.AutoIdChain.StepName;
import org.autoid.pose.station.AutoIdChain.Trace;
import org.autoid.pose.testing.Dnsmasq;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

import java.net.InetSocketAddress;
import java.nio.charset.StandardCharsets;
import java.time.Duration;
import java.util.List;
import java.util.Map;
import java.util.Optional;

import static org.assertj.core.api.Assertions.assertThat;

/** The teaching chain through a real DNS server (dnsmasq, NAPTR) and a real HTTP PML server on loopback. */
class AutoIdChainTest {
    static final String PML = """
            <PML><MSR LABEL="Length" M="1">0.10</MSR><MSR LABEL="Width" M="1">0.05</MSR>
            <MSR LABEL="Height" M="1">0.05</MSR></PML>""";
    static final Map<String, String> DOCS = Map.of(
            "/box.pml", PML,
            "/noheight.pml", "<PML><MSR LABEL=\"Length\" M=\"1\">0.10</MSR><MSR LABEL=\"Width\" M=\"1\">0.05</MSR></PML>",
            "/dtd.pml", "<?xml version=\"1.0\"?><!DOCTYPE PML [<!ENTITY x SYSTEM \"file:///etc/passwd\">]><PML>&x;</PML>");
    static HttpServer http;
    static Dnsmasq dns;
    static AutoIdChain chain;

    @BeforeAll
    static void start() throws Exception {
        http = HttpServer.create(new InetSocketAddress("127.0.0.1", 0), 0);
        http.createContext("/", ex -> {
            String doc = DOCS.get(ex.getRequestURI().getPath());
            byte[] body = (doc == null ? "not here" : doc).getBytes(StandardCharsets.UTF_8);
            ex.sendResponseHeaders(doc == null ? 404 : 200, body.length);
            ex.getResponseBody().write(body);
            ex.close();
        });
        http.start();
        String base = "http://127.0.0.1:" + http.getAddress().getPort();
        dns = Dnsmasq.start("onsepc.com", 60, List.of(
                "12345.95100000.gid.id.onsepc.com,10,10,u,EPC+pml,!^.*$!" + base + "/box.pml!",
                "12345.95100000.gid.id.onsepc.com,5,10,u,EPC+html,!^.*$!" + base + "/page.html!",
                "404.95100000.gid.id.onsepc.com,10,10,u,EPC+pml,!^.*$!" + base + "/missing.pml!",
                "7.95100000.gid.id.onsepc.com,10,10,u,EPC+pml,!^.*$!" + base + "/noheight.pml!",
                "8.95100000.gid.id.onsepc.com,10,10,u,EPC+pml,!^.*$!" + base + "/dtd.pml!"));
        OnsResolver ons = OnsResolver.dns(dns.address(), Duration.ofSeconds(3), "onsepc.com");
        PmlClient pml = new PmlClient(Duration.ofSeconds(3), Duration.ofSeconds(5), 64 * 1024, 3);
        chain = new AutoIdChain(ons, pml::fetch);
    }

    @AfterAll
    static void stop() throws Exception {
        if (http != null) http.stop(0);
        if (dns != null) dns.close();
    }

    private static Trace run(String uri) {
        return chain.run(Epc.parse(uri).toHex(), Optional.of("READ ANT,EPCID\n1 H" + Epc.parse(uri).toHex() + "\nOK>"));
    }

    @Test
    void theSampleBoxGoesThroughEveryStep() {
        Trace t = run("urn:epc:id:gid:95100000.12345.1");
        assertThat(t.failure()).isEmpty();
        assertThat(t.steps()).extracting(AutoIdChain.Step::outcome).containsOnly(Outcome.OK);
        assertThat(t.steps()).extracting(AutoIdChain.Step::name).containsExactly(StepName.values());
        assertThat(t.step(StepName.READER_REPLY).text()).contains("1 H3");
        assertThat(t.bits()).hasSize(4);
        assertThat(t.step(StepName.PURE_URI).text()).startsWith("urn:epc:id:gid:95100000.12345.1");
        assertThat(t.step(StepName.ONS_NAME).text()).startsWith("12345.95100000.gid.id.onsepc.com");
        // both records served, the html one dropped for its service, the pml one taken
        assertThat(t.ons().records()).hasSize(2);
        assertThat(t.ons().records()).filteredOn(v -> v.rank() == 1).singleElement()
                .satisfies(v -> assertThat(v.record().service()).isEqualTo("EPC+pml"));
        assertThat(t.step(StepName.PML_URL).text()).endsWith("/box.pml");
        assertThat(t.pmlText()).contains("LABEL=\"Height\"");
        assertThat(t.pmlRead()).containsExactly("Length", "Width", "Height");
        assertThat(t.info().dimensions().height()).isEqualTo(0.05);
        assertThat(t.step(StepName.DIMENSIONS).text()).contains("module 5.56 mm").contains("default rule");
    }

    @Test
    void aFailureShowsAtItsStepAndTheStepsAfterItAreSkipped() {
        Trace nx = run("urn:epc:id:gid:95100000.999.1");
        assertThat(nx.failure().get().name()).isEqualTo(StepName.NAPTR);
        assertThat(nx.failure().get().text()).contains("no such domain").contains("999.95100000.gid.id.onsepc.com");
        assertThat(nx.step(StepName.PML_URL).outcome()).isEqualTo(Outcome.SKIPPED);
        assertThat(nx.step(StepName.DIMENSIONS).outcome()).isEqualTo(Outcome.SKIPPED);

        Trace missing = run("urn:epc:id:gid:95100000.404.1");
        assertThat(missing.failure().get().name()).isEqualTo(StepName.PML_DOCUMENT);
        assertThat(missing.failure().get().text()).contains("404");
        assertThat(missing.step(StepName.PML_URL).outcome()).isEqualTo(Outcome.OK);

        Trace noHeight = run("urn:epc:id:gid:95100000.7.1");
        assertThat(noHeight.failure().get().name()).isEqualTo(StepName.PML_DOCUMENT);
        assertThat(noHeight.failure().get().text()).contains("Height");
        assertThat(noHeight.pmlRead()).containsExactly("Length", "Width");
        assertThat(noHeight.step(StepName.DIMENSIONS).outcome()).isEqualTo(Outcome.SKIPPED);

        Trace dtd = run("urn:epc:id:gid:95100000.8.1");
        assertThat(dtd.failure().get().name()).isEqualTo(StepName.PML_DOCUMENT);
        assertThat(dtd.failure().get().text()).containsIgnoringCase("DOCTYPE");
        assertThat(dtd.pmlText()).contains("<!DOCTYPE");
    }

    @Test
    void anEpcOfAnUnknownSchemeStopsAtTheBits() {
        Trace t = chain.run("E2801160600002054A5B2B2C", Optional.empty());
        assertThat(t.failure().get().name()).isEqualTo(StepName.BITS);
        assertThat(t.failure().get().text()).startsWith("unknown scheme");
        assertThat(t.step(StepName.READER_REPLY).text()).startsWith("HE280");
        assertThat(t.step(StepName.ONS_NAME).outcome()).isEqualTo(Outcome.SKIPPED);
    }

    @Test
    void theEmbeddedTableShowsItsEntryAsTheRecordTaken() {
        AutoIdChain embedded = new AutoIdChain(StaticOnsTable.embedded(), new PmlClient()::fetch);
        Trace t = embedded.run(Epc.parse("urn:epc:id:gid:95100000.12345.1").toHex(), Optional.empty());
        assertThat(t.failure()).isEmpty();
        assertThat(t.ons().source()).startsWith("static ONS table");
        assertThat(t.ons().records()).first().satisfies(v -> assertThat(v.rank()).isEqualTo(1));
        assertThat(t.pmlRead()).containsExactly("Length", "Width", "Height", "Module");
        assertThat(t.step(StepName.DIMENSIONS).text()).contains("module 5.00 mm").contains("stated in the PML");
    }
}

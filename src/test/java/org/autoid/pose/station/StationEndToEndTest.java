package org.autoid.pose.station;

import com.sun.net.httpserver.HttpServer;
import org.autoid.pose.adapter.camera.SimulatedCamera.Placement;
import org.autoid.pose.adapter.ons.OnsResolver;
import org.autoid.pose.adapter.pml.PmlClient;
import org.autoid.pose.adapter.reader.BriReader;
import org.autoid.pose.adapter.reader.BriReaderConfig;
import org.autoid.pose.adapter.reader.ConnectionState;
import org.autoid.pose.adapter.reader.SerialLink;
import org.autoid.pose.adapter.reader.SocatPtyPair;
import org.autoid.pose.core.autoid.Epc;
import org.autoid.pose.core.geometry.Side;
import org.autoid.pose.testing.Dnsmasq;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.io.OutputStream;
import java.net.DatagramSocket;
import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.net.URI;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.List;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.atomic.AtomicReference;

import static org.assertj.core.api.Assertions.assertThat;
import static org.autoid.pose.station.StationSimTest.assertMatchesTruth;
import static org.autoid.pose.station.StationSimTest.await;

/**
 * The station with real parts: the BRI simulator across a socat pty pair (jSerialComm on both
 * ends), ONS through dnsmasq, the PML over HTTP from the JDK server, frames from the renderer
 * (the simulated camera). Poses are checked against the renderer's ground truth; faults (reader
 * unplugged, an ONS server that never answers) are reported and recovered from.
 */
class StationEndToEndTest {
    @TempDir
    Path dir;
    HttpServer http;
    String pmlUrl;
    final List<StationEvent> events = new CopyOnWriteArrayList<>();

    @BeforeEach
    void pmlServer() throws Exception {
        byte[] pml = Files.readAllBytes(Path.of("samples/box.pml"));
        http = HttpServer.create(new InetSocketAddress(InetAddress.getLoopbackAddress(), 0), 0);
        http.createContext("/pml/12345.xml", x -> {
            x.sendResponseHeaders(200, pml.length);
            try (OutputStream o = x.getResponseBody()) {
                o.write(pml);
            }
        });
        http.start();
        pmlUrl = "http://127.0.0.1:" + http.getAddress().getPort() + "/pml/12345.xml";
    }

    @AfterEach
    void stopHttp() {
        http.stop(0);
    }

    private Dnsmasq dns() throws Exception {
        return Dnsmasq.start("onsepc.com", 60, List.of("12345.95100000.gid.id.onsepc.com,10,10,u,EPC+pml,!^.*$!" + pmlUrl + "!"));
    }

    private static BriReader ptyReader(SocatPtyPair pty) {
        return new BriReader(SerialLink.opener(pty.hostEnd(), SerialLink.DEFAULT_BAUD),
                BriReaderConfig.defaults().withReplyTimeout(Duration.ofMillis(400)).withBackoff(Duration.ofMillis(50), Duration.ofMillis(300)),
                "pty " + pty.hostEnd());
    }

    private long poses() {
        return events.stream().filter(e -> e instanceof PoseEvent).count();
    }

    private List<PoseEvent> posesAfter(int index) {
        return List.copyOf(events).subList(index, events.size()).stream().filter(e -> e instanceof PoseEvent).map(e -> (PoseEvent) e).toList();
    }

    static void assertNoFrameLostOrDuplicated(List<StationEvent> events, Station st) {
        List<FrameEvent> frames = events.stream().filter(e -> e instanceof FrameEvent).map(e -> (FrameEvent) e).toList();
        for (int i = 1; i < frames.size(); i++)
            assertThat(frames.get(i).frame().seq()).as("frame seqs strictly increasing").isGreaterThan(frames.get(i - 1).frame().seq());
        Station.Stats s = st.stats();
        assertThat((long) frames.size()).as("one event per processed frame").isEqualTo(s.processed());
        assertThat(s.captured()).as("every captured frame processed or counted as dropped").isEqualTo(s.processed() + s.dropped());
        long dropped = frames.stream().mapToLong(f -> f.frame().dropped()).sum();
        assertThat(dropped).isEqualTo(s.dropped());
    }

    @Test
    void ptyReaderDnsmasqOnsHttpPmlRenderedFrames() throws Exception {
        try (SimulatedStation sim = SimulatedStation.paperRig(320, 240, 25);
             SocatPtyPair pty = new SocatPtyPair(dir);
             Dnsmasq dns = dns()) {
            sim.place(Placement.at(Side.TOP, 0.07, -0.02, 250));
            sim.simulator().serveSerial(pty.deviceEnd());
            Station st = new Station(StationConfig.builder(sim.camera(), ptyReader(pty), sim.cameraParams())
                    .ons(OnsResolver.dns(dns.address(), Duration.ofSeconds(1), "onsepc.com")).pml(new PmlClient())
                    .pollPeriod(Duration.ofMillis(60)).misses(2).build());
            st.addListener(events::add);
            st.start();
            try {
                await(events, ev -> poses() >= 4, Duration.ofSeconds(15));
                assertThat(events).anyMatch(e -> e instanceof ObjectInfoEvent o && o.ok());
                assertThat(st.objectInfo(sim.epcHex())).hasValueSatisfying(i -> assertThat(i.dimensions().module()).isEqualTo(0.005));
                // Another pose: side 5 up, elsewhere in the field.
                sim.place(Placement.at(Side.LEFT, 0.02, 0.03, 77));
                int mark = events.size();
                await(events, ev -> posesAfter(mark).stream().filter(p -> p.result().pose().estimate().pose().sideUp() == Side.LEFT).count() >= 3,
                        Duration.ofSeconds(10));

                // Reader unplugged mid-run: socat killed, both pty ends vanish.
                pty.kill();
                await(events, ev -> ev.stream().anyMatch(e -> e instanceof ReaderEvent r
                        && (!r.readError().isEmpty() || r.status().state() == ConnectionState.RECONNECTING)), Duration.ofSeconds(10));
                int unplugged = events.size();
                // Issue 13: after the departure rule's time (2 misses x 60 ms) without a successful read the field
                // empties, reason "reader offline", and the frames carry the reader's state while it is not connected.
                await(events, ev -> ev.subList(unplugged, ev.size()).stream().anyMatch(e -> e instanceof TagDepartedEvent d
                        && d.reason().equals(TagDepartedEvent.READER_OFFLINE)), Duration.ofSeconds(10));
                int offline = events.size();
                await(events, ev -> ev.subList(offline, ev.size()).stream().anyMatch(e -> e instanceof NoTagEvent n && n.frame().reader() != null),
                        Duration.ofSeconds(10));
                assertThat(posesAfter(offline + 1)).isEmpty();
                NoTagEvent nt = events.subList(offline, events.size()).stream().filter(e -> e instanceof NoTagEvent n && n.frame().reader() != null)
                        .map(e -> (NoTagEvent) e).findFirst().orElseThrow();
                assertThat(StationJson.lines(nt, 0.12).get(0).get("reader").asText()).isIn("reconnecting", "disconnected", "failed");
                // Plugged back in: the tag arrives again and poses follow.
                pty.start();
                sim.simulator().serveSerial(pty.deviceEnd());
                await(events, ev -> ev.subList(unplugged, ev.size()).stream().anyMatch(e -> e instanceof ReaderEvent r
                        && r.status().state() == ConnectionState.CONNECTED), Duration.ofSeconds(15));
                int replugged = events.size();
                await(events, ev -> posesAfter(replugged).size() >= 2, Duration.ofSeconds(10));
                // The reader works again: the box leaves the field and the tag departs.
                sim.place(Placement.none());
                await(events, ev -> ev.stream().anyMatch(e -> e instanceof TagDepartedEvent), Duration.ofSeconds(10));
                int gone = events.size();
                await(events, ev -> ev.subList(gone, ev.size()).stream().anyMatch(e -> e instanceof NoTagEvent), Duration.ofSeconds(10));
            } finally {
                st.stop();
            }
            for (StationEvent e : events)
                if (e instanceof PoseEvent p) {
                    assertMatchesTruth(p, sim.camera().truthOf(p.frame().seq()));
                    assertThat(p.result().epc()).contains(Epc.parse("urn:epc:id:gid:95100000.12345.1"));
                }
            assertThat(events.stream().filter(e -> e instanceof PoseEvent).count()).isGreaterThanOrEqualTo(9);
            assertNoFrameLostOrDuplicated(events, st);
        }
    }

    /** An ONS that can be switched from a silent server to dnsmasq, as when the network comes back. */
    static final class SwitchableOns implements OnsResolver {
        final AtomicReference<OnsResolver> target;

        SwitchableOns(OnsResolver first) {
            target = new AtomicReference<>(first);
        }

        @Override
        public CompletableFuture<List<URI>> resolveAsync(Epc epc, String service) {
            return target.get().resolveAsync(epc, service);
        }
    }

    @Test
    void aLookupThatNeverAnswersFailsWithinTheTimeoutAndIsRetried() throws Exception {
        try (SimulatedStation sim = SimulatedStation.paperRig(320, 240, 25);
             DatagramSocket silent = new DatagramSocket(new InetSocketAddress(InetAddress.getLoopbackAddress(), 0));
             Dnsmasq dns = dns()) {
            sim.place(Placement.at(Side.TOP, 0.05, 0.0, 10));
            // The DNS timeout is long, the station's lookup timeout short: the station's own timeout fires.
            SwitchableOns ons = new SwitchableOns(OnsResolver.dns(new InetSocketAddress("127.0.0.1", silent.getLocalPort()),
                    Duration.ofSeconds(5), "onsepc.com"));
            Station st = new Station(StationConfig.builder(sim.camera(), sim.newInProcessReader(), sim.cameraParams())
                    .ons(ons).pollPeriod(Duration.ofMillis(50)).lookupTimeout(Duration.ofMillis(400)).lookupRetry(Duration.ofMillis(300)).build());
            st.addListener(events::add);
            long t0 = System.nanoTime();
            st.start();
            try {
                await(events, ev -> ev.stream().anyMatch(e -> e instanceof ObjectInfoEvent o && !o.ok()), Duration.ofSeconds(10));
                ObjectInfoEvent failed = events.stream().filter(e -> e instanceof ObjectInfoEvent).map(e -> (ObjectInfoEvent) e).findFirst().orElseThrow();
                assertThat(failed.error()).contains("took longer than 400 ms").contains("urn:epc:id:gid:95100000.12345.1");
                assertThat(failed.lookupMs()).isBetween(350.0, 3000.0);
                // Frames never waited for the lookup: they were processed meanwhile, pending then failed.
                assertThat(events).anyMatch(e -> e instanceof LookupPendingEvent);
                await(events, ev -> ev.stream().anyMatch(e -> e instanceof LookupFailedEvent), Duration.ofSeconds(5));
                // The network comes back: the retry succeeds and poses follow.
                ons.target.set(OnsResolver.dns(dns.address(), Duration.ofSeconds(1), "onsepc.com"));
                await(events, ev -> poses() >= 3, Duration.ofSeconds(15));
            } finally {
                st.stop();
            }
            for (StationEvent e : events)
                if (e instanceof PoseEvent p) assertMatchesTruth(p, sim.camera().truthOf(p.frame().seq()));
            assertNoFrameLostOrDuplicated(events, st);
            assertThat((System.nanoTime() - t0) / 1e9).isLessThan(20);
        }
    }
}

package org.autoid.pose.station;

import org.autoid.pose.adapter.camera.SimulatedCamera.Placement;
import org.autoid.pose.adapter.reader.ConnectionState;
import org.autoid.pose.adapter.reader.llrp.LlrpReader;
import org.autoid.pose.adapter.reader.llrp.LlrpReaderConfig;
import org.autoid.pose.adapter.reader.sim.SimTag;
import org.autoid.pose.adapter.reader.sim.llrp.LlrpSimulator;
import org.autoid.pose.core.geometry.Side;
import org.junit.jupiter.api.Test;

import java.time.Duration;
import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;

import static org.assertj.core.api.Assertions.assertThat;
import static org.autoid.pose.station.StationSimTest.assertMatchesTruth;
import static org.autoid.pose.station.StationSimTest.await;

/**
 * The station end to end with an LLRP reader: the LLRP simulator over loopback TCP reads the
 * simulated station's field (the box's tag is in it while the box is under the antenna), the
 * embedded ONS table and PML, frames from the renderer. Also: an EPC of no scheme the station
 * decodes, and the reader killed and restarted.
 */
class StationLlrpTest {
    static final String UNKNOWN = "E20000000000000000000001";

    @Test
    void posesWithAnLlrpReaderUnknownSchemesAndAReaderRestart() throws Exception {
        try (SimulatedStation sim = SimulatedStation.paperRig(320, 240, 25)) {
            LlrpSimulator llrp = new LlrpSimulator(sim.simulator().field(), 4, 50);
            int port = llrp.listenTcp(0).port();
            LlrpReader reader = LlrpReader.tcp("127.0.0.1:" + port, LlrpReaderConfig.defaults()
                    .withResponseTimeout(Duration.ofSeconds(2)).withKeepalive(Duration.ofMillis(200), Duration.ofSeconds(2))
                    .withBackoff(Duration.ofMillis(50), Duration.ofMillis(300)));
            sim.place(Placement.at(Side.TOP, 0.06, 0.02, 33));
            List<StationEvent> events = new CopyOnWriteArrayList<>();
            Station st = new Station(StationConfig.builder(sim.camera(), reader, sim.cameraParams())
                    .pollPeriod(Duration.ofMillis(60)).misses(3).build());
            st.addListener(events::add);
            st.start();
            try {
                await(events, ev -> ev.stream().filter(e -> e instanceof PoseEvent).count() >= 3, Duration.ofSeconds(30));
                for (StationEvent e : events) {
                    if (e instanceof PoseEvent p) {
                        assertMatchesTruth(p, sim.camera().truthOf(p.frame().seq()));
                        assertThat(p.result().epcText()).isEqualTo("urn:epc:id:gid:95100000.12345.1");
                    }
                }
                assertThat(events).anyMatch(e -> e instanceof ReaderEvent r && r.status().state() == ConnectionState.CONNECTED
                        && r.status().reason().contains(LlrpSimulator.FIRMWARE));

                // A tag of no scheme the station decodes: reported with its hex, never dropped.
                sim.simulator().field().add(SimTag.of(UNKNOWN, 1));
                await(events, ev -> ev.stream().anyMatch(e -> e instanceof FrameEvent f && f.results().stream()
                        .anyMatch(t -> t.epcHex().equals(UNKNOWN))), Duration.ofSeconds(30));
                FrameEvent withUnknown = (FrameEvent) events.stream().filter(e -> e instanceof FrameEvent f && f.results().stream()
                        .anyMatch(t -> t.epcHex().equals(UNKNOWN))).findFirst().orElseThrow();
                TagResult unknown = withUnknown.results().stream().filter(t -> t.epcHex().equals(UNKNOWN)).findFirst().orElseThrow();
                assertThat(unknown.epcText()).isEqualTo(UNKNOWN);
                assertThat(unknown.message()).contains(UNKNOWN).contains("unknown scheme");
                assertThat(StationJson.lines(withUnknown, 0.5)).anySatisfy(line -> {
                    assertThat(line.get("epc").asText()).isEqualTo(UNKNOWN);
                    assertThat(line.get("status").asText()).isEqualTo("lookup-failed");
                    assertThat(line.get("message").asText()).contains("unknown scheme");
                });
                sim.simulator().field().remove(UNKNOWN);

                // The reader killed and started again on the same port: the station reconnects.
                llrp.close();
                await(events, ev -> ev.stream().anyMatch(e -> e instanceof ReaderEvent r
                        && r.status().state() == ConnectionState.RECONNECTING), Duration.ofSeconds(30));
                int away = events.size();
                llrp = new LlrpSimulator(sim.simulator().field(), 4, 50);
                llrp.listenTcp(port);
                await(events, ev -> ev.subList(away, ev.size()).stream().anyMatch(e -> e instanceof ReaderEvent r
                        && r.status().state() == ConnectionState.CONNECTED), Duration.ofSeconds(30));
                // The box leaves: the tag departs and frames have no tag.
                sim.place(Placement.none());
                await(events, ev -> ev.subList(away, ev.size()).stream().anyMatch(e -> e instanceof TagDepartedEvent d
                        && d.lastSeen().epcHex().equals(sim.epcHex())), Duration.ofSeconds(30));
            } finally {
                st.stop();
                llrp.close();
            }
        }
    }
}

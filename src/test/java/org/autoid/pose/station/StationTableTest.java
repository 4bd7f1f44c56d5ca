package org.autoid.pose.station;

import org.autoid.pose.adapter.camera.FolderFrameSource;
import org.autoid.pose.adapter.ons.StaticOnsTable;
import org.autoid.pose.adapter.reader.BriReader;
import org.autoid.pose.adapter.reader.BriReaderConfig;
import org.autoid.pose.adapter.reader.SerialLink;
import org.autoid.pose.adapter.reader.SocatPtyPair;
import org.autoid.pose.adapter.reader.sim.BriSimulator;
import org.autoid.pose.adapter.reader.sim.SimTag;
import org.autoid.pose.core.autoid.Epc;
import org.autoid.pose.core.geometry.Pose;
import org.autoid.pose.core.geometry.Side;
import org.autoid.pose.core.sim.SceneRenderer;
import org.autoid.pose.core.sim.SceneSpec;
import org.autoid.pose.core.sim.SceneSuites;
import org.autoid.pose.core.track.AntennaZones;
import org.autoid.pose.core.track.Zone;
import org.autoid.pose.core.vision.image.RgbU8;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.nio.file.Path;
import java.time.Duration;
import java.util.List;
import java.util.Map;
import java.util.concurrent.CopyOnWriteArrayList;

import static org.assertj.core.api.Assertions.assertThat;
import static org.autoid.pose.station.StationSimTest.await;

/**
 * Issue 13's zone target through the whole station with real parts: the BRI simulator with two
 * antennas across a socat pty pair, two identical boxes (same PML, same module) rendered in one
 * frame. Placed within one poll on different zones they are bound by zone and each gets its own
 * pose; in the same zone both are {@code ambiguous}, with the reason.
 */
class StationTableTest {
    static final AntennaZones ZONES = new AntennaZones(Map.of(
            1, new Zone.Polygon(List.of(new double[] {-0.15, -0.15}, new double[] {0.05, -0.15}, new double[] {0.05, 0.15}, new double[] {-0.15, 0.15})),
            2, new Zone.Polygon(List.of(new double[] {0.05, -0.15}, new double[] {0.25, -0.15}, new double[] {0.25, 0.15}, new double[] {0.05, 0.15}))));
    static final String A = Epc.parse("urn:epc:id:gid:95100000.12345.7").toHex(), B = Epc.parse("urn:epc:id:gid:95100000.12345.8").toHex();

    @TempDir
    Path dir;

    static RgbU8 twoBoxes(SceneSpec base, double ax, double ay, double bx, double by) {
        var box = SceneSuites.paperBox();
        return SceneRenderer.renderSeveral(base.toBuilder().boxVisible(false).build(), List.of(
                new SceneRenderer.Placed(box, Pose.resting(box, Side.TOP, ax, ay, 30)),
                new SceneRenderer.Placed(box, Pose.resting(box, Side.TOP, bx, by, 200))), List.of());
    }

    private List<StationEvent> run(RgbU8 frame, List<SimTag> tags, java.util.function.Predicate<List<StationEvent>> until) throws Exception {
        SceneSpec base = SimulatedStation.scene(640, 480, 0);
        List<StationEvent> events = new CopyOnWriteArrayList<>();
        Path d = java.nio.file.Files.createDirectories(dir.resolve("pty" + System.nanoTime()));
        try (SocatPtyPair pty = new SocatPtyPair(d); BriSimulator bs = new BriSimulator()) {
        bs.serveSerial(pty.deviceEnd());
        bs.setTags(tags); // both tags enter within one poll
        BriReader reader = new BriReader(SerialLink.opener(pty.hostEnd(), SerialLink.DEFAULT_BAUD),
                BriReaderConfig.defaults().withAntennas(List.of(1, 2)).withReplyTimeout(Duration.ofMillis(500))
                        .withBackoff(Duration.ofMillis(50), Duration.ofMillis(300)), "pty " + pty.hostEnd());
        Station st = new Station(StationConfig.builder(FolderFrameSource.ofImages(List.of(frame), 20, true), reader, base.camera())
                .ons(StaticOnsTable.embedded()).antennaZones(ZONES).build());
        st.addListener(events::add);
        st.start();
        try {
            await(events, until, Duration.ofSeconds(20));
        } finally {
            st.stop();
        }
        }
        return events;
    }

    @Test
    void twoIdenticalBoxesOnDifferentZonesAreBoundByZoneAndInOneZoneAmbiguous() throws Exception {
        SceneSpec base = SimulatedStation.scene(640, 480, 0);
        {
            // A at x = -0.05 (zone 1), B at x = 0.15 (zone 2)
            List<StationEvent> ev = run(twoBoxes(base, -0.05, 0.03, 0.15, -0.03), List.of(SimTag.of(A, 1), SimTag.of(B, 2)),
                    e -> e.stream().filter(x -> x instanceof SeveralTagsEvent s && s.poses().size() == 2).count() >= 3);
            assertThat(ev).filteredOn(e -> e instanceof TagBindingEvent).extracting(e -> ((TagBindingEvent) e).boundBy()).containsOnly("zone");
            SeveralTagsEvent s = ev.stream().filter(x -> x instanceof SeveralTagsEvent t && t.poses().size() == 2).map(x -> (SeveralTagsEvent) x)
                    .reduce((p, q) -> q).orElseThrow();
            for (TagResult r : s.results()) {
                var c = r.pose().estimate().pose().centre();
                double expectX = r.epcHex().equals(A) ? -0.05 : 0.15;
                assertThat(Math.abs(c.x() - expectX)).as("%s at its own box", r.epcHex()).isLessThan(0.002);
                assertThat(r.boundBy()).isEqualTo("zone");
                assertThat(r.trackId()).isPositive();
            }
            var lines = StationJson.lines(s, 0.12);
            assertThat(lines.get(0).get("bound_by").asText()).isEqualTo("zone");
            assertThat(lines.get(0).get("track_id").asLong()).isNotEqualTo(lines.get(1).get("track_id").asLong());
            assertThat(lines.get(0).has("reader")).isFalse();
            List<String> keys = new java.util.ArrayList<>();
            lines.get(0).fieldNames().forEachRemaining(keys::add);
            assertThat(keys).endsWith("tags", "track_id", "bound_by");

            // Both in zone 1 (both read on antenna 1 only): ambiguous, never a guess, for as long as they stay.
            List<StationEvent> ev2 = run(twoBoxes(base, -0.09, 0.05, -0.01, -0.05), List.of(SimTag.of(A, 1), SimTag.of(B, 1)),
                    e -> e.stream().filter(x -> x instanceof SeveralTagsEvent t && t.results().stream()
                            .allMatch(r -> r.status() == TagResult.Status.AMBIGUOUS && r.message().contains("zone"))).count() >= 20);
            assertThat(ev2).noneMatch(e -> e instanceof TagBindingEvent);
            assertThat(ev2).noneMatch(e -> e instanceof SeveralTagsEvent t && !t.poses().isEmpty());
        }
    }
}

package org.autoid.pose.station;

import org.autoid.pose.adapter.camera.FolderFrameSource;
import org.autoid.pose.adapter.ons.StaticOnsTable;
import org.autoid.pose.adapter.reader.BriReaderConfig;
import org.autoid.pose.adapter.reader.sim.BriSimulator;
import org.autoid.pose.adapter.reader.sim.SimTag;
import org.autoid.pose.core.autoid.Epc;
import org.autoid.pose.core.geometry.BoxDimensions;
import org.autoid.pose.core.geometry.Side;
import org.autoid.pose.core.sim.SceneRenderer;
import org.autoid.pose.core.sim.SceneSpec;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;

import static org.assertj.core.api.Assertions.assertThat;
import static org.autoid.pose.station.StationSimTest.await;

/** Two tagged boxes of different products in the field, both markers in view: one pose each, by module. */
class StationSeveralTagsTest {
    @TempDir
    Path dir;

    static String pml(double l, double w, double h, double module) {
        return "<PML><MSR LABEL=\"Length\" M=\"1\">" + l + "</MSR><MSR LABEL=\"Width\" M=\"1\">" + w
                + "</MSR><MSR LABEL=\"Height\" M=\"1\">" + h + "</MSR><MSR LABEL=\"Module\" M=\"1\">" + module + "</MSR></PML>";
    }

    @Test
    void eachBoxGetsItsOwnMarker() throws Exception {
        BoxDimensions small = new BoxDimensions(0.10, 0.05, 0.05, 0.005), big = new BoxDimensions(0.16, 0.09, 0.05, 0.009);
        Files.writeString(dir.resolve("small.xml"), pml(0.10, 0.05, 0.05, 0.005));
        Files.writeString(dir.resolve("big.xml"), pml(0.16, 0.09, 0.05, 0.009));
        Files.writeString(dir.resolve("ons.txt"), "urn:epc:idpat:gid:95100000.12345.* small.xml\nurn:epc:idpat:gid:95100000.12346.* big.xml\n");
        String smallHex = Epc.parse("urn:epc:id:gid:95100000.12345.7").toHex(), bigHex = Epc.parse("urn:epc:id:gid:95100000.12346.8").toHex();
        SceneSpec base = SimulatedStation.scene(640, 480, 0);
        SceneSpec a = base.toBuilder().box(small).resting(Side.TOP, -0.06, 0.03, 30).build();
        SceneSpec b = base.toBuilder().box(big).resting(Side.TOP, 0.12, -0.03, 200).build();
        var frame = BoxMatcherTest.twoBoxes(a, b);
        List<StationEvent> events = new CopyOnWriteArrayList<>();
        try (BriSimulator bs = new BriSimulator()) {
            bs.setTags(List.of(SimTag.of(smallHex, 1), SimTag.of(bigHex, 1)));
            Station st = new Station(StationConfig.builder(FolderFrameSource.ofImages(List.of(frame), 20, true),
                    bs.newInProcessReader(BriReaderConfig.defaults()), base.camera())
                    .ons(StaticOnsTable.load(dir.resolve("ons.txt"))).pollPeriod(Duration.ofMillis(30)).build());
            st.addListener(events::add);
            st.start();
            try {
                await(events, ev -> ev.stream().anyMatch(e -> e instanceof SeveralTagsEvent s && s.poses().size() == 2), Duration.ofSeconds(10));
            } finally {
                st.stop();
            }
            assertThat(st.objectInfo(bigHex)).hasValueSatisfying(i -> assertThat(i.dimensions()).isEqualTo(big));
        }
        SeveralTagsEvent s = events.stream().filter(e -> e instanceof SeveralTagsEvent x && x.poses().size() == 2)
                .map(e -> (SeveralTagsEvent) e).findFirst().orElseThrow();
        for (TagResult r : s.results()) {
            SceneSpec truth = r.epcHex().equals(smallHex) ? a : b;
            var c = r.pose().estimate().pose().centre();
            assertThat(c.minus(SceneRenderer.groundTruth(truth).pose().centre()).norm()).isLessThan(0.0015);
        }
        // JSON: one line per tag, same frame_seq.
        var lines = StationJson.lines(s, 0.12);
        assertThat(lines).hasSize(2);
        assertThat(lines.get(0).get("frame_seq").asLong()).isEqualTo(lines.get(1).get("frame_seq").asLong());
        assertThat(lines.get(0).get("tags").asInt()).isEqualTo(2);
    }
}

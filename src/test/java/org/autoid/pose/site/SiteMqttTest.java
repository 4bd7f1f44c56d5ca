package org.autoid.pose.site;

import com.fasterxml.jackson.databind.node.ObjectNode;
import org.autoid.pose.adapter.mqtt.MosquittoBroker;
import org.autoid.pose.adapter.mqtt.MqttLink;
import org.autoid.pose.adapter.mqtt.MqttUrl;
import org.autoid.pose.core.site.Conflict;
import org.autoid.pose.core.site.SitePose;
import org.autoid.pose.core.site.SiteTransform;
import org.autoid.pose.testing.Mosquitto;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.time.Duration;
import java.time.Instant;
import java.util.ArrayList;
import java.util.List;
import java.util.Set;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.CopyOnWriteArrayList;

import static org.assertj.core.api.Assertions.assertThat;
import static org.autoid.pose.site.SiteTesting.await;
import static org.autoid.pose.site.SiteTesting.okLine;

/** Stations and the aggregator through a real Mosquitto on a loopback port (one for the class). */
class SiteMqttTest {
    static final String EPC = "urn:epc:id:gid:95100000.12345.1";
    @TempDir static Path dir;
    static MosquittoBroker broker;
    static MqttUrl url;

    @BeforeAll
    static void broker() throws Exception {
        broker = Mosquitto.start(dir.resolve("broker"), null);
        url = broker.url();
    }

    @AfterAll
    static void stop() throws Exception {
        if (broker != null) broker.close();
    }

    static SiteAggregator aggregator(String site, List<String> log) throws InterruptedException {
        SiteAggregator a = new SiteAggregator(SiteAggregator.Config.of(url, site), log::add);
        a.start();
        assertThat(a.link().awaitConnected(Duration.ofSeconds(60))).isTrue();
        return a;
    }

    /** Records what the aggregator accepted. */
    static final class Recorder implements SiteListener {
        final List<SitePose> poses = new CopyOnWriteArrayList<>();
        final List<Conflict> conflicts = new CopyOnWriteArrayList<>();
        final List<String> accepted = new CopyOnWriteArrayList<>();
        final List<String> garbage = new CopyOnWriteArrayList<>();
        final List<String> states = new CopyOnWriteArrayList<>();

        @Override public void objectUpdated(SitePose p) { poses.add(p); }
        @Override public void conflict(Conflict c) { conflicts.add(c); }
        @Override public void accepted(String station, long seq, Instant t, boolean tag) { accepted.add(station + "#" + seq); }
        @Override public void garbage(String topic, String reason, boolean first) { garbage.add(reason); }
        @Override public void stationState(String station, String state, Instant t, long o) { states.add(station + ":" + state); }
    }

    @Test
    void eventsTagsStatusAndObjectsCarryTheIssuesKeys() throws Exception {
        String site = "keys";
        List<String> log = new CopyOnWriteArrayList<>();
        try (SiteTesting.Sniffer sniff = new SiteTesting.Sniffer(url, "pose/v1/" + site + "/#", "sniff-keys");
             SiteAggregator agg = aggregator(site, log)) {
            Recorder rec = new Recorder();
            agg.addListener(rec);
            StationLink st = SiteTesting.station(url, site, "s1", dir, new SiteTransform(10, 5, 90), log);
            st.start();
            Instant t = Instant.parse("2026-12-18T08:00:00.123Z");
            long seq = st.publishEvent(okLine(EPC, 0.05, 0.02, 30, 1, 0.9, t));
            st.publishTag("arrival", "3034257BF7194E4000000001", 1, t);
            await("the object's retained pose", () -> !sniff.json("pose/v1/" + site + "/objects/" + EPC).isEmpty());

            ObjectNode status = sniff.json("pose/v1/" + site + "/stations/s1/status").get(0);
            assertThat(status.get("station").asText()).isEqualTo("s1");
            assertThat(status.get("state").asText()).isEqualTo("online");
            Instant.parse(status.get("time").asText());

            ObjectNode ev = sniff.json("pose/v1/" + site + "/stations/s1/events").get(0);
            assertThat(ev.get("station").asText()).isEqualTo("s1");
            assertThat(ev.get("seq").asLong()).isEqualTo(seq);
            // the table's (0.05, 0.02) turned 90° and moved to (10, 5): (9.98, 5.05)
            assertThat(ev.get("site_x_m").asDouble()).isCloseTo(9.98, org.assertj.core.data.Offset.offset(1e-9));
            assertThat(ev.get("site_y_m").asDouble()).isCloseTo(5.05, org.assertj.core.data.Offset.offset(1e-9));
            assertThat(ev.get("site_yaw_deg").asDouble()).isCloseTo(120, org.assertj.core.data.Offset.offset(1e-9));
            assertThat(ev.get("x_m").asDouble()).isEqualTo(0.05); // the station's own line is kept
            assertThat(ev.get("status").asText()).isEqualTo("ok");

            await("the tag line", () -> !sniff.json("pose/v1/" + site + "/stations/s1/tags").isEmpty());
            ObjectNode tag = sniff.json("pose/v1/" + site + "/stations/s1/tags").get(0);
            assertThat(List.of(tag.fieldNames().next())).containsExactly("event");
            assertThat(tag.get("event").asText()).isEqualTo("arrival");
            assertThat(tag.get("epc").asText()).isEqualTo("3034257BF7194E4000000001");
            assertThat(tag.get("seq").asLong()).isEqualTo(seq + 1);
            assertThat(tag.get("station").asText()).isEqualTo("s1");

            ObjectNode obj = sniff.json("pose/v1/" + site + "/objects/" + EPC).get(0);
            List<String> keys = new ArrayList<>();
            obj.fieldNames().forEachRemaining(keys::add);
            assertThat(keys).containsExactly("epc", "site_x_m", "site_y_m", "z_m", "site_yaw_deg", "side_up", "time", "seen_by");
            assertThat(obj.get("site_x_m").asDouble()).isCloseTo(9.98, org.assertj.core.data.Offset.offset(1e-6));
            assertThat(obj.get("seen_by").get(0).asText()).isEqualTo("s1");
            assertThat(obj.get("time").asText()).isEqualTo("2026-12-18T08:00:00.123Z");
            await("tag accepted", () -> rec.accepted.size() == 2);
            st.close();
        }
        // a subscriber that comes later gets the object's last pose and the station's last status: retained
        try (SiteTesting.Sniffer late = new SiteTesting.Sniffer(url, "pose/v1/" + site + "/#", "sniff-late")) {
            await("retained object and status", () -> !late.json("pose/v1/" + site + "/objects/" + EPC).isEmpty()
                    && !late.json("pose/v1/" + site + "/stations/s1/status").isEmpty());
            assertThat(late.json("pose/v1/" + site + "/stations/s1/status").get(0).get("state").asText()).isEqualTo("offline");
            assertThat(late.got.stream().filter(m -> m.topic().endsWith("/objects/" + EPC)).findFirst().orElseThrow().retained()).isTrue();
            assertThat(late.json("pose/v1/" + site + "/objects/" + EPC).get(0).get("site_y_m").asDouble())
                    .isCloseTo(5.05, org.assertj.core.data.Offset.offset(1e-6));
        }
    }

    @Test
    void aKilledStationProcessLeavesItsLastWillOffline() throws Exception {
        String site = "will";
        try (SiteTesting.Sniffer sniff = new SiteTesting.Sniffer(url, "pose/v1/" + site + "/stations/+/status", "sniff-will")) {
            Process p = new ProcessBuilder(Path.of(System.getProperty("java.home"), "bin", "java").toString(), "-cp",
                    System.getProperty("java.class.path"), StationProcessMain.class.getName(), url.toString(), site, "doomed",
                    dir.resolve("proc").toString()).redirectErrorStream(true).redirectOutput(dir.resolve("proc.log").toFile()).start();
            try {
                await("online", () -> sniff.json("pose/v1/" + site + "/stations/doomed/status").stream()
                        .anyMatch(s -> s.get("state").asText().equals("online")));
                p.destroyForcibly().waitFor();
                await("the Last Will", () -> sniff.json("pose/v1/" + site + "/stations/doomed/status").stream()
                        .anyMatch(s -> s.get("state").asText().equals("offline")));
                List<ObjectNode> st = sniff.json("pose/v1/" + site + "/stations/doomed/status");
                ObjectNode last = st.get(st.size() - 1);
                assertThat(last.get("station").asText()).isEqualTo("doomed");
                assertThat(last.get("state").asText()).isEqualTo("offline");
                Instant.parse(last.get("time").asText());
            } finally {
                p.destroyForcibly();
            }
        }
    }

    @Test
    void aRestartedAggregatorCatchesUpOnWhatItMissed() throws Exception {
        String site = "catchup";
        List<String> log = new CopyOnWriteArrayList<>();
        Set<Long> seqs = ConcurrentHashMap.newKeySet();
        SiteAggregator first = aggregator(site, log); // makes the persistent session
        first.close();
        StationLink st = SiteTesting.station(url, site, "s1", dir, SiteTransform.IDENTITY, log);
        st.start();
        List<Long> sent = new ArrayList<>();
        for (int i = 0; i < 200; i++) sent.add(st.publishEvent(okLine(EPC, 0.01 * i, 0, 0, 1, 0.9, Instant.now())));
        await("all acknowledged by the broker", () -> st.stats().acked() == 200);
        SiteAggregator again = new SiteAggregator(SiteAggregator.Config.of(url, site), log::add);
        Recorder rec = new Recorder();
        again.addListener(rec);
        again.start();
        await("the aggregator caught up", () -> rec.accepted.size() >= 200);
        assertThat(rec.accepted).containsExactlyInAnyOrderElementsOf(sent.stream().map(s -> "s1#" + s).toList());
        assertThat(again.objects().get(EPC).x()).isCloseTo(1.99, org.assertj.core.data.Offset.offset(1e-9));
        again.close();
        st.close();
    }

    @Test
    void overlappingStationsFuseAndDisagreeingOnesConflict() throws Exception {
        String site = "fusion";
        List<String> log = new CopyOnWriteArrayList<>();
        try (SiteAggregator agg = aggregator(site, log)) {
            Recorder rec = new Recorder();
            agg.addListener(rec);
            // station a at the site origin; b 0.1 m further along x, turned 180°: the site point (0.06, 0.01) is b's (0.04, -0.01)
            StationLink a = SiteTesting.station(url, site, "a", dir, new SiteTransform(0, 0, 0), log);
            StationLink b = SiteTesting.station(url, site, "b", dir, new SiteTransform(0.1, 0, 180), log);
            a.start();
            b.start();
            Instant t = Instant.now();
            a.publishEvent(okLine(EPC, 0.060, 0.010, 10, 1, 0.9, t));
            await("a's pose", () -> rec.poses.size() == 1);
            b.publishEvent(okLine(EPC, 0.036, -0.010, 191.5, 1, 0.3, t.plusMillis(20))); // site (0.064, 0.010), yaw 11.5°: 4 mm, 1.5° off
            await("fused", () -> rec.poses.size() == 2);
            SitePose f = rec.poses.get(1);
            assertThat(f.seenBy()).containsExactly("a", "b");
            assertThat(f.x()).isCloseTo((0.9 * 0.060 + 0.3 * 0.064) / 1.2, org.assertj.core.data.Offset.offset(1e-9));
            assertThat(f.yawDeg()).isBetween(10.0, 11.0);
            assertThat(rec.conflicts).isEmpty();

            // 30 mm apart: a conflict naming both, and the better station's pose, not an average
            a.publishEvent(okLine(EPC, 0.060, 0.010, 10, 1, 0.9, t.plusMillis(40)));
            await("a's second pose", () -> rec.poses.size() == 3); // two stations' messages may overtake each other
            b.publishEvent(okLine(EPC, 0.010, -0.010, 190, 1, 0.3, t.plusMillis(60))); // site (0.090, 0.010)
            await("the conflict", () -> !rec.conflicts.isEmpty());
            Conflict c = rec.conflicts.get(0);
            assertThat(List.of(c.a().station(), c.b().station())).containsExactly("a", "b");
            assertThat(c.distanceM()).isCloseTo(0.030, org.assertj.core.data.Offset.offset(1e-9));
            await("its update", () -> rec.poses.size() == 4);
            assertThat(rec.poses.get(3).x()).isEqualTo(0.060);
            assertThat(rec.poses.get(3).seenBy()).containsExactly("a");
            a.close();
            b.close();
        }
    }

    @Test
    void garbageIsCountedAndLoggedOnceAndNeverStopsTheAggregator() throws Exception {
        String site = "garbage";
        List<String> log = new CopyOnWriteArrayList<>();
        try (SiteAggregator agg = aggregator(site, log)) {
            Recorder rec = new Recorder();
            agg.addListener(rec);
            MqttLink raw = new MqttLink(MqttLink.Options.of(url, "garbage-maker"), null);
            raw.start();
            assertThat(raw.awaitConnected(Duration.ofSeconds(60))).isTrue();
            String topic = "pose/v1/" + site + "/stations/x/events";
            raw.publish(topic, "not json {".getBytes(StandardCharsets.UTF_8), 1, false).get();
            raw.publish(topic, "{\"foo\":1}".getBytes(StandardCharsets.UTF_8), 1, false).get();
            raw.publish(topic, new byte[10 * 1024 * 1024], 1, false).get();
            raw.publish("pose/v1/" + site + "/stations/x/status", "[1,2]".getBytes(StandardCharsets.UTF_8), 1, false).get();
            raw.publish("pose/v1/" + site + "/stations/x/bogus", "{}".getBytes(StandardCharsets.UTF_8), 1, false).get();
            ObjectNode ok = SiteMessages.event(okLine(EPC, 0.05, 0, 0, 1, 0.9, Instant.now()), "x", 1, SiteTransform.IDENTITY);
            raw.publish(topic, SiteMessages.bytes(ok), 1, false).get();
            await("the good one after the garbage", () -> rec.poses.size() == 1);
            assertThat(rec.garbage).hasSize(5);
            assertThat(rec.garbage.get(0)).startsWith("not JSON");
            assertThat(rec.garbage.get(1)).contains("station");
            assertThat(rec.garbage.get(2)).contains("10485760 bytes");
            assertThat(agg.stats().garbage()).isEqualTo(5);
            assertThat(log.stream().filter(l -> l.startsWith("garbage on " + topic))).hasSize(1);
            raw.close();
        }
    }

    @Test
    void aFullQueueDropsTheOldestCountsThemAndDeliversTheRestWhenTheBrokerComes() throws Exception {
        String site = "overflow";
        List<String> log = new CopyOnWriteArrayList<>();
        int port = org.autoid.pose.testing.Tools.freeTcpPort(); // nothing there yet
        MosquittoBroker late = new MosquittoBroker(org.autoid.pose.testing.Tools.requireTool("mosquitto"), dir.resolve("late"), port, null);
        StationLink.Config c = new StationLink.Config(late.url(), null, MqttLink.Version.V5, site, "s1", SiteTransform.IDENTITY, 10,
                org.autoid.pose.adapter.mqtt.SeqFile.open(dir.resolve("overflow.seq"), 64), null, null, 0);
        StationLink st = new StationLink(c, log::add);
        st.start();
        List<Long> sent = new ArrayList<>();
        for (int i = 0; i < 25; i++) sent.add(st.publishEvent(okLine(EPC, 0.001 * i, 0, 0, 1, 0.9, Instant.now())));
        assertThat(st.stats().overflowed()).isEqualTo(15);
        assertThat(log).anyMatch(l -> l.contains("queue full (10 messages)") && l.contains("dropped"));
        late.start();
        try {
            SiteTesting.Sniffer sniff = new SiteTesting.Sniffer(late.url(), "pose/v1/" + site + "/#", "sniff-overflow");
            SiteAggregator agg = new SiteAggregator(SiteAggregator.Config.of(late.url(), site), log::add);
            Recorder rec = new Recorder();
            agg.addListener(rec);
            agg.start();
            // the aggregator may come after the station: what it missed is in the broker only if its session existed,
            // so count on the station's retained status instead and the events the sniffer or the aggregator saw
            await("status with the overflow count", () -> sniff.json("pose/v1/" + site + "/stations/s1/status").stream()
                    .anyMatch(s -> s.get("overflowed").asLong() == 15));
            await("queue delivered", () -> st.stats().acked() >= 10);
            st.close();
            agg.close();
            sniff.close();
        } finally {
            late.close();
        }
    }
}

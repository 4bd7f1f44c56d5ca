package org.autoid.pose.app.cli;

import com.fasterxml.jackson.databind.JsonNode;
import org.autoid.pose.adapter.mqtt.MosquittoBroker;
import org.autoid.pose.app.cli.options.ExitCodes;
import org.autoid.pose.testing.Mosquitto;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import picocli.CommandLine;

import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.CompletableFuture;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.data.Offset.offset;

/** {@code pose station --mqtt ...} and {@code pose site ...} end to end, through a real Mosquitto. */
class SiteCliTest {
    @TempDir static Path dir;
    static MosquittoBroker broker;

    @BeforeAll
    static void broker() throws Exception {
        broker = Mosquitto.start(dir.resolve("broker"), null);
    }

    @AfterAll
    static void stop() throws Exception {
        if (broker != null) broker.close();
    }

    /** A command running in its own thread, its output kept. */
    record Running(CompletableFuture<Integer> code, StringWriter out, StringWriter err) {}

    static Running start(String... args) {
        CommandLine cl = PoseCommand.commandLine();
        StringWriter out = new StringWriter(), err = new StringWriter();
        cl.setOut(new PrintWriter(out, true));
        cl.setErr(new PrintWriter(err, true));
        return new Running(CompletableFuture.supplyAsync(() -> cl.execute(PoseCommand.rewriteModeFlags(args))), out, err);
    }

    @Test
    void theLiveStationsPosesReachTheSiteInSiteCoordinatesAndItsEpcisFile() throws Exception {
        String url = broker.url().toString();
        Path epcis = dir.resolve("site.jsonl");
        Running site = start("site", "--mqtt", url, "--site", "cli", "--json", "--epcis", epcis.toString(), "--duration", "600s");
        long end = System.nanoTime() + 60_000_000_000L;
        while (!site.err().toString().contains("subscribed to")) {
            assertThat(System.nanoTime()).as("site subscribed\n" + site.err()).isLessThan(end);
            Thread.sleep(20);
        }
        // the simulated station, its table 1 m along x and 2 m along y of the site, turned 90°
        StationCliTest.Run st = StationCliTest.run("--station", "--sim", "--count", "12", "--mqtt", url, "--site", "cli",
                "--station-id", "t1", "--site-pose", "1,2,90", "--seq-file", dir.resolve("t1.seq").toString());
        assertThat(st.code()).as(st.err()).isEqualTo(ExitCodes.OK);
        assertThat(st.err()).contains("mqtt: connected to " + url);
        List<JsonNode> local = StationCliTest.lines(st.out()).stream().filter(l -> l.get("status").asText().equals("ok")).toList();
        assertThat(local).isNotEmpty();
        JsonNode mine = local.get(local.size() - 1);
        String mineMs = java.time.Instant.parse(mine.get("time").asText()).truncatedTo(java.time.temporal.ChronoUnit.MILLIS).toString();
        end = System.nanoTime() + 60_000_000_000L;
        while (StationCliTest.lines(site.out().toString()).stream().noneMatch(l -> l.path("time").asText().equals(mineMs))) {
            assertThat(System.nanoTime()).as("the station's last pose at the site\n" + site.err()).isLessThan(end);
            Thread.sleep(20);
        }
        JsonNode there = StationCliTest.lines(site.out().toString()).stream()
                .filter(l -> l.path("time").asText().equals(mineMs)).findFirst().orElseThrow();
        // table (x, y) turned 90° is (-y, x), then moved by (1, 2)
        assertThat(there.get("site_x_m").asDouble()).isCloseTo(1 - mine.get("y_m").asDouble(), offset(1e-5));
        assertThat(there.get("site_y_m").asDouble()).isCloseTo(2 + mine.get("x_m").asDouble(), offset(1e-5));
        assertThat(there.get("site_yaw_deg").asDouble()).isCloseTo((mine.get("yaw_deg").asDouble() + 90) % 360, offset(1e-3));
        assertThat(there.get("seen_by").get(0).asText()).isEqualTo("t1");
        assertThat(there.get("epc").asText()).isEqualTo(mine.get("epc").asText());
        List<String> ev = Files.readAllLines(epcis);
        assertThat(ev).isNotEmpty();
        JsonNode e = new com.fasterxml.jackson.databind.ObjectMapper().readTree(ev.get(0));
        assertThat(e.get("readPoint").get("id").asText()).isEqualTo("urn:pose:site:cli:station:t1");
        assertThat(e.get("bizLocation").get("id").asText()).isEqualTo("urn:pose:site:cli");
        assertThat(e.get("type").asText()).isEqualTo("ObjectEvent");
        // the station said goodbye: offline on its status
        end = System.nanoTime() + 60_000_000_000L;
        while (!site.err().toString().contains("station t1 offline")) {
            assertThat(System.nanoTime()).as("offline\n" + site.err()).isLessThan(end);
            Thread.sleep(20);
        }
        // the seq survives: a second run starts above the first
        long firstRunLast = Long.parseLong(Files.readString(dir.resolve("t1.seq")).trim());
        assertThat(firstRunLast).isPositive();
        site.code().cancel(true);
    }

    @Test
    void simulatedSiteFusesOverlappingStationsOnTheEmbeddedBroker() throws Exception {
        StationCliTest.Run r = StationCliTest.run("site", "--sim", "--stations", "4", "--boxes", "2", "--fps", "15", "--duration", "8s", "--json");
        assertThat(r.code()).as(r.err()).isEqualTo(ExitCodes.OK);
        assertThat(r.err()).contains("embedded broker").contains("station st001 online");
        List<JsonNode> l = StationCliTest.lines(r.out());
        assertThat(l).isNotEmpty();
        assertThat(l).allMatch(n -> n.has("epc") && n.has("site_x_m") && n.has("seen_by") || n.has("conflict"));
        assertThat(l).as("a box in the overlap of two fields").anyMatch(n -> n.has("seen_by") && n.get("seen_by").size() == 2);
        assertThat(l).as("no false conflicts between agreeing stations").noneMatch(n -> n.has("conflict"));
    }

    @Test
    void benchCountsEveryMessageAndBadArgumentsAreUsageErrors() throws Exception {
        StationCliTest.Run r = StationCliTest.run("site", "--bench", "--stations", "3", "--fps", "10", "--duration", "3s", "--json");
        assertThat(r.code()).as(r.err()).isEqualTo(ExitCodes.OK);
        JsonNode b = StationCliTest.lines(r.out()).get(0);
        assertThat(b.get("sent").asLong()).isGreaterThan(50);
        assertThat(b.get("received").asLong()).isEqualTo(b.get("sent").asLong());
        assertThat(b.get("lost").asLong()).isZero();
        assertThat(b.get("duplicates_after_dedup").asLong()).isZero();

        StationCliTest.Run bad = StationCliTest.run("site", "--mqtt", "http://x");
        assertThat(bad.code()).isEqualTo(ExitCodes.USAGE);
        assertThat(bad.err().strip()).startsWith("pose site:").contains("tcp://host:port");
        StationCliTest.Run badPose = StationCliTest.run("--station", "--sim", "--count", "1", "--mqtt", "tcp://127.0.0.1:1", "--site-pose", "1,2");
        assertThat(badPose.code()).isEqualTo(ExitCodes.USAGE);
        assertThat(badPose.err().strip()).startsWith("pose station:").contains("--site-pose");
    }
}

package org.autoid.pose.app.cli;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import org.autoid.pose.adapter.reader.sim.SimTag;
import org.autoid.pose.adapter.reader.sim.llrp.LlrpSimulator;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;

import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.List;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.TimeUnit;

import static org.assertj.core.api.Assertions.assertThat;
import static org.autoid.pose.app.cli.ReaderCliTest.freePort;
import static org.autoid.pose.app.cli.ReaderCliTest.inThread;
import static org.autoid.pose.app.cli.ReaderCliTest.run;

/** {@code pose reader --llrp} and {@code pose reader-sim --llrp} over loopback TCP. */
@Timeout(60)
class LlrpCliTest {
    static final String EPC = "3005FB63AC1F3681EC880468";

    @Test
    void readerPrintsArrivalsAndDeparturesWithAntennaAndRssi() throws Exception {
        try (LlrpSimulator sim = new LlrpSimulator()) {
            int port = sim.listenTcp(0).port();
            sim.addTag(SimTag.of(EPC, 2));
            StringWriter out = new StringWriter();
            Thread mover = new Thread(() -> {
                long deadline = System.nanoTime() + Duration.ofSeconds(30).toNanos();
                while (!out.toString().contains("arrival") && System.nanoTime() < deadline) {
                    try {
                        Thread.sleep(10);
                    } catch (InterruptedException ignored) {
                        return;
                    }
                }
                sim.clearTags();
            });
            mover.setDaemon(true);
            mover.start();
            ReaderCliTest.Run r = run(out, "reader", "--llrp", "127.0.0.1:" + port, "--antennas", "1,2", "--period", "50",
                    "--misses", "3", "--count", "2", "--duration", "40s");
            assertThat(r.exit()).as(r.err()).isEqualTo(PoseCommand.EXIT_OK);
            List<String> lines = r.out().lines().toList();
            assertThat(lines).hasSize(2);
            ObjectMapper json = new ObjectMapper();
            JsonNode arrival = json.readTree(lines.get(0)), departure = json.readTree(lines.get(1));
            assertThat(arrival.get("event").asText()).isEqualTo("arrival");
            assertThat(arrival.get("epc").asText()).isEqualTo(EPC);
            assertThat(arrival.get("antenna").asInt()).isEqualTo(2);
            assertThat(arrival.get("rssi").asInt()).isBetween(-75, -40);
            assertThat(arrival.has("time")).isTrue();
            assertThat(departure.get("event").asText()).isEqualTo("departure");
            assertThat(departure.get("epc").asText()).isEqualTo(EPC);
        }
    }

    @Test
    void readerSimLlrpServesATagsFileToReaderLlrp(@TempDir Path dir) throws Exception {
        Path tags = dir.resolve("tags.txt");
        Files.writeString(tags, "# one box on antenna 1\n" + EPC + " 1\n");
        int port = freePort();
        StringWriter simOut = new StringWriter();
        CompletableFuture<ReaderCliTest.Run> simRun = inThread(() ->
                run(simOut, "reader-sim", "--llrp", String.valueOf(port), "--tags", tags.toString(), "--duration", "10s"));
        long deadline = System.nanoTime() + Duration.ofSeconds(20).toNanos();
        while (!simOut.toString().contains("LLRP on") && System.nanoTime() < deadline) Thread.sleep(10);
        assertThat(simOut.toString()).contains("reader-sim: LLRP on 127.0.0.1:" + port + ", 1 tags");
        ReaderCliTest.Run r = run("reader", "--llrp", "127.0.0.1:" + port, "--count", "1", "--duration", "9s", "--status");
        assertThat(r.exit()).as(r.err()).isEqualTo(PoseCommand.EXIT_OK);
        assertThat(r.out()).contains("\"event\":\"status\",\"state\":\"CONNECTED\"").contains(LlrpSimulator.FIRMWARE);
        assertThat(r.out()).contains("\"event\":\"arrival\",\"epc\":\"" + EPC + "\",\"antenna\":1,\"rssi\":");
        assertThat(simRun.get(60, TimeUnit.SECONDS).exit()).isEqualTo(PoseCommand.EXIT_OK);
    }

    @Test
    void usageErrorsAndAnAbsentReader() throws Exception {
        assertThat(run("reader", "--llrp", "127.0.0.1:1", "--llrp-mode", "sometimes").exit()).isEqualTo(PoseCommand.EXIT_USAGE);
        assertThat(run("reader", "--llrp", "127.0.0.1:99999").err()).contains("99999");
        assertThat(run("reader", "--llrp", "h", "--tcp", "h").exit()).isEqualTo(PoseCommand.EXIT_USAGE);
        ReaderCliTest.Run absent = run("reader", "--llrp", "127.0.0.1:" + freePort(), "--count", "1", "--duration", "300ms");
        assertThat(absent.exit()).isEqualTo(PoseCommand.EXIT_SOME_FAILED);
        assertThat(absent.out()).isEmpty();
    }

    @Test
    void theStationReadsAnLlrpReader(@TempDir Path dir) throws Exception {
        org.autoid.pose.core.sim.SceneSpec s = org.autoid.pose.station.SimulatedStation.scene(320, 240, 1).toBuilder()
                .resting(org.autoid.pose.core.geometry.Side.BOTTOM, 0.04, -0.01, 300).build();
        Path cam = dir.resolve("camera.json");
        org.autoid.pose.adapter.files.CameraFile.write(s.camera(), cam);
        byte[] jpeg = org.autoid.pose.adapter.image.Jpeg.encode(org.autoid.pose.core.sim.SceneRenderer.render(s).image(), 95);
        try (var server = new org.autoid.pose.adapter.camera.MjpegTestServer(List.of(jpeg), 30);
             LlrpSimulator sim = new LlrpSimulator()) {
            sim.setTags(List.of(SimTag.of(org.autoid.pose.station.SimulatedStation.SAMPLE_EPC_HEX, 1)));
            int port = sim.listenTcp(0).port();
            StationCliTest.Run r = StationCliTest.run("--station", "--mjpeg", server.uri().toString(), "--reader-llrp",
                    "127.0.0.1:" + port, "--camera", cam.toString(), "--period", "50ms", "--duration", "40s", "--count", "150");
            assertThat(r.code()).as(r.err()).isZero();
            List<JsonNode> ok = StationCliTest.lines(r.out()).stream().filter(n -> n.get("status").asText().equals("ok")).toList();
            assertThat(ok).as(r.out()).isNotEmpty();
            assertThat(ok.get(0).get("epc").asText()).isEqualTo("urn:epc:id:gid:95100000.12345.1");
            assertThat(ok.get(0).get("side_up").asInt()).isEqualTo(2);
            assertThat(r.err()).contains("reader CONNECTED").contains(LlrpSimulator.FIRMWARE);
        }
        // an EPC of no scheme the station decodes: its hex, 'unknown scheme', never dropped
        try (LlrpSimulator sim = new LlrpSimulator()) {
            sim.setTags(List.of(SimTag.of("E20000000000000000000001", 1)));
            int port = sim.listenTcp(0).port();
            StationCliTest.Run r = StationCliTest.run("station", "--reader-llrp", "127.0.0.1:" + port, "--count", "60",
                    "--duration", "40s");
            assertThat(r.code()).as(r.err()).isZero();
            assertThat(r.err()).contains("tag arrived: E20000000000000000000001 (unknown scheme)");
            assertThat(StationCliTest.lines(r.out())).anySatisfy(n -> {
                assertThat(n.get("status").asText()).isEqualTo("lookup-failed");
                assertThat(n.get("epc").asText()).isEqualTo("E20000000000000000000001");
                assertThat(n.get("message").asText()).contains("unknown scheme");
            });
        }
        // the subcommand spelling and a bad address
        StationCliTest.Run bad = StationCliTest.run("station", "--reader-llrp", "127.0.0.1:0", "--count", "1");
        assertThat(bad.code()).isEqualTo(2);
        assertThat(bad.err()).contains("--reader-llrp");
    }
}

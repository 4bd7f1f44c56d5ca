package org.autoid.pose.app.cli;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import org.autoid.pose.adapter.image.ImageFiles;
import org.autoid.pose.core.geometry.Side;
import org.autoid.pose.core.sim.SceneRenderer;
import org.autoid.pose.core.sim.SceneSpec;
import org.autoid.pose.station.SimulatedStation;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import picocli.CommandLine;

import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Iterator;
import java.util.List;

import static org.assertj.core.api.Assertions.assertThat;

class StationCliTest {
    @TempDir
    Path dir;

    record Run(int code, String out, String err) {}

    static Run run(String... args) {
        CommandLine cl = PoseCommand.commandLine();
        StringWriter out = new StringWriter(), err = new StringWriter();
        cl.setOut(new PrintWriter(out));
        cl.setErr(new PrintWriter(err));
        int code = cl.execute(PoseCommand.rewriteModeFlags(args));
        return new Run(code, out.toString(), err.toString());
    }

    static List<JsonNode> lines(String out) throws Exception {
        ObjectMapper m = new ObjectMapper();
        List<JsonNode> l = new ArrayList<>();
        for (String s : out.split("\n")) if (!s.isBlank()) l.add(m.readTree(s));
        return l;
    }

    static final List<String> KEYS = List.of("image", "status", "message", "epc", "side_up", "side_down", "x_m", "y_m", "z_m",
            "yaw_deg", "qw", "qx", "qy", "qz", "u_px", "v_px", "angle_img_deg", "quality", "frame_seq", "time", "t_capture_ms",
            "t_wait_ms", "t_detect_ms", "t_pose_ms", "latency_ms", "dropped", "tags", "track_id", "bound_by"); // issue 13: after the existing keys

    @Test
    void simulatedStationPrintsJsonLinesWithTheBatchKeysFirstAndWritesEpcis() throws Exception {
        Path epcis = dir.resolve("events.jsonl");
        // 40 frames: the first lookup (JAXB's start-up) can take a second on a loaded machine
        Run r = run("--station", "--sim", "--count", "40", "--fps", "30", "--epcis", epcis.toString(), "--biz-step", "inspecting");
        assertThat(r.code()).as(r.err()).isZero();
        List<JsonNode> l = lines(r.out());
        assertThat(l).hasSize(40);
        for (JsonNode n : l) {
            List<String> keys = new ArrayList<>();
            for (Iterator<String> it = n.fieldNames(); it.hasNext(); ) keys.add(it.next());
            assertThat(keys).containsExactlyElementsOf(KEYS);
        }
        List<JsonNode> ok = l.stream().filter(n -> n.get("status").asText().equals("ok")).toList();
        assertThat(ok).isNotEmpty();
        assertThat(ok.get(0).get("epc").asText()).isEqualTo("urn:epc:id:gid:95100000.12345.1");
        assertThat(ok.get(0).get("z_m").asDouble()).isEqualTo(0.025);
        assertThat(ok).allSatisfy(n -> {
            assertThat(n.get("bound_by").asText()).isEqualTo("module"); // one box: the only EPC whose PML fits
            assertThat(n.get("track_id").asLong()).isPositive();
        });
        assertThat(r.err()).contains("tag arrived").contains("frames captured");
        List<JsonNode> ev = lines(Files.readString(epcis));
        assertThat(ev).hasSize(ok.size());
        JsonNode e = ev.get(0);
        assertThat(e.get("type").asText()).isEqualTo("ObjectEvent");
        assertThat(e.get("action").asText()).isEqualTo("OBSERVE");
        assertThat(e.get("bizStep").asText()).isEqualTo("inspecting");
        assertThat(e.get("epcList").get(0).asText()).isEqualTo("urn:epc:id:gid:95100000.12345.1");
        assertThat(e.get("eventTime").asText()).endsWith("Z");
        assertThat(e.get("eventTimeZoneOffset").asText()).isEqualTo("+00:00");
        assertThat(e.get("readPoint").get("id").asText()).startsWith("urn:epc:id:sgln:");
        assertThat(e.get("@context").get(1).get("pose").asText()).isEqualTo("https://example.org/pose-station/");
        assertThat(e.get("pose:position").get("x").asDouble()).isEqualTo(ok.get(0).get("x_m").asDouble(), org.assertj.core.data.Offset.offset(1e-6));
        assertThat(e.get("pose:sideUp").asInt()).isEqualTo(ok.get(0).get("side_up").asInt());
        assertThat(e.get("pose:quaternion").get("w").isNumber()).isTrue();
    }

    @Test
    void aFolderPlayedOnceStopsAtItsEnd() throws Exception {
        SceneSpec s = SimulatedStation.scene(320, 240, 1).toBuilder().resting(Side.TOP, 0.05, 0.02, 75).build();
        Path frames = Files.createDirectory(dir.resolve("frames"));
        for (int i = 0; i < 4; i++) ImageFiles.write(SceneRenderer.render(s).image(), frames.resolve("f" + i + ".png"));
        Run r = run("--station", "--frames", frames.toString(), "--once", "--fps", "4", "--quiet");
        assertThat(r.code()).as(r.err()).isZero();
        List<JsonNode> l = lines(r.out());
        assertThat(l.size()).isBetween(1, 4);
        assertThat(l.get(l.size() - 1).get("status").asText()).as(r.out()).isEqualTo("ok");
        assertThat(l.get(l.size() - 1).get("yaw_deg").asDouble()).isEqualTo(75, org.assertj.core.data.Offset.offset(0.5));
        assertThat(l.get(l.size() - 1).get("image").asText()).startsWith(frames.toString()).endsWith(".png");
    }

    @Test
    void mjpegCameraAndATcpReader() throws Exception {
        SceneSpec s = SimulatedStation.scene(320, 240, 1).toBuilder().resting(Side.BOTTOM, 0.04, -0.01, 300).build();
        Path cam = dir.resolve("camera.json");
        org.autoid.pose.adapter.files.CameraFile.write(s.camera(), cam);
        byte[] jpeg = org.autoid.pose.adapter.image.Jpeg.encode(SceneRenderer.render(s).image(), 95);
        try (var server = new org.autoid.pose.adapter.camera.MjpegTestServer(List.of(jpeg), 30);
             var sim = new org.autoid.pose.adapter.reader.sim.BriSimulator()) {
            sim.setTags(List.of(org.autoid.pose.adapter.reader.sim.SimTag.of(SimulatedStation.SAMPLE_EPC_HEX, 1)));
            var tcp = sim.listenTcp(0);
            Run r = run("--station", "--mjpeg", server.uri().toString(), "--reader-tcp", "127.0.0.1:" + tcp.port(),
                    "--camera", cam.toString(), "--period", "50ms", "--duration", "20s", "--count", "25");
            assertThat(r.code()).as(r.err()).isZero();
            List<JsonNode> ok = lines(r.out()).stream().filter(n -> n.get("status").asText().equals("ok")).toList();
            assertThat(ok).as(r.out()).isNotEmpty();
            assertThat(ok.get(0).get("side_up").asInt()).isEqualTo(2);
            assertThat(ok.get(0).get("yaw_deg").asDouble()).isEqualTo(300, org.assertj.core.data.Offset.offset(0.5));
            assertThat(r.err()).contains("camera streaming (mjpeg http://127.0.0.1:");
        }
    }

    @Test
    void badArgumentsExit2WithOneLine() {
        Run r = run("--station", "--sim", "--size", "big");
        assertThat(r.code()).isEqualTo(2);
        assertThat(r.err().strip()).contains("--size must be WxH").doesNotContain("\n");
        assertThat(run("--station", "--frames", dir.resolve("nothing").toString()).code()).isEqualTo(2);
        assertThat(run("--station", "--sim", "--frames", "x").code()).isEqualTo(2);
        assertThat(run("--station", "--epc", "nonsense").code()).isEqualTo(2);
    }

    @Test
    void benchPrintsLatencyAndFps() throws Exception {
        Run r = run("station", "--bench", "--size", "320x240", "--duration", "2s", "--json");
        assertThat(r.code()).as(r.err()).isZero();
        JsonNode n = lines(r.out()).get(0);
        assertThat(n.get("processed_fps").asDouble()).isGreaterThan(10);
        assertThat(n.get("latency_median_ms").asDouble()).isGreaterThan(0).isLessThan(1000);
        assertThat(n.get("ok_fraction").asDouble()).isGreaterThan(0.9);
        // Tracked frames and where their time goes (issue 16): the detector's own stages, medians.
        assertThat(n.get("tracked_fraction").asDouble()).isGreaterThan(0.5);
        for (String stage : new String[] {"gray", "threshold", "label", "localize"})
            assertThat(n.get("detect_tracked_" + stage + "_median_ms").asDouble()).as(stage).isGreaterThan(0).isLessThan(n.get("detect_tracked_p95_ms").asDouble() + 1e-9);
        // and split in two: the change grid with the arrival check, then the region search
        for (String part : new String[] {"change", "search"})
            assertThat(n.get("detect_tracked_" + part + "_median_ms").asDouble()).as(part).isGreaterThan(0).isLessThan(n.get("detect_tracked_p95_ms").asDouble() + 1e-9);
    }
}

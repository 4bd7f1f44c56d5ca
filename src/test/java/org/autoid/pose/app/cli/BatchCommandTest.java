package org.autoid.pose.app.cli;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import org.autoid.pose.adapter.files.CameraFile;
import org.autoid.pose.adapter.image.ImageFiles;
import org.autoid.pose.core.geometry.CameraParams;
import org.autoid.pose.core.sim.RenderedScene;
import org.autoid.pose.core.sim.SceneRenderer;
import org.autoid.pose.core.sim.SceneSpec;
import org.autoid.pose.core.sim.SceneSuites;
import org.junit.jupiter.api.BeforeAll;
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
import static org.assertj.core.api.Assertions.within;

/** {@code pose --batch} end to end on rendered images in a temporary folder. */
class BatchCommandTest {
    static final List<String> KEYS = List.of("image", "status", "message", "epc", "side_up", "side_down", "x_m", "y_m", "z_m",
            "yaw_deg", "qw", "qx", "qy", "qz", "u_px", "v_px", "angle_img_deg", "quality");
    static final ObjectMapper JSON = new ObjectMapper();

    @TempDir static Path dir;
    static Path images, camera, pml;
    static List<RenderedScene> scenes = new ArrayList<>();

    @BeforeAll
    static void renderScenes() throws Exception {
        images = Files.createDirectory(dir.resolve("frames"));
        int i = 0;
        for (SceneSpec s : SceneSuites.suite(SceneSuites.NOMINAL, 10, 77)) {
            RenderedScene r = SceneRenderer.render(s);
            scenes.add(r);
            ImageFiles.write(r.image(), images.resolve(String.format("f%02d.png", i++)));
        }
        camera = dir.resolve("camera.json");
        CameraFile.write(CameraParams.paperRig(), camera);
        pml = dir.resolve("box.pml");
        Files.writeString(pml, "<PML><MSR LABEL=\"Length\" M=\"1\">0.10</MSR><MSR LABEL=\"Width\" M=\"1\">0.05</MSR>"
                + "<MSR LABEL=\"Height\" M=\"1\">0.05</MSR><MSR LABEL=\"Module\" M=\"1\">0.005</MSR></PML>");
    }

    record Run(int exit, String err) {}

    static Run run(String... args) {
        StringWriter err = new StringWriter();
        CommandLine cl = PoseCommand.commandLine();
        cl.setErr(new PrintWriter(err, true));
        int code = cl.execute(PoseCommand.rewriteModeFlags(args));
        return new Run(code, err.toString());
    }

    static List<JsonNode> lines(Path f) throws Exception {
        List<JsonNode> out = new ArrayList<>();
        for (String l : Files.readAllLines(f)) out.add(JSON.readTree(l));
        return out;
    }

    @Test
    void posesInInputOrderWithExactlyTheContractKeys() throws Exception {
        Path out = dir.resolve("out.jsonl");
        Run r = run("--batch", images.toString(), "--camera", camera.toString(), "--pml", pml.toString(), "--out", out.toString(), "--threads", "2", "--quiet");
        assertThat(r.exit()).as(r.err()).isZero();
        assertThat(r.err()).contains("10 images: 10 ok");
        List<JsonNode> rows = lines(out);
        assertThat(rows).hasSize(10);
        for (int i = 0; i < rows.size(); i++) {
            JsonNode row = rows.get(i);
            List<String> keys = new ArrayList<>();
            for (Iterator<String> it = row.fieldNames(); it.hasNext(); ) keys.add(it.next());
            assertThat(keys).containsExactlyElementsOf(KEYS);
            assertThat(row.get("image").asText()).endsWith(String.format("f%02d.png", i));
            var truth = scenes.get(i).truth();
            assertThat(row.get("status").asText()).isEqualTo("ok");
            assertThat(row.get("side_up").asInt()).isEqualTo(truth.sideUp());
            assertThat(row.get("side_down").asInt()).isEqualTo(truth.sideDown());
            assertThat(row.get("x_m").asDouble()).isCloseTo(truth.pose().centre().x(), within(0.0005));
            assertThat(row.get("y_m").asDouble()).isCloseTo(truth.pose().centre().y(), within(0.0005));
            assertThat(row.get("z_m").asDouble()).isCloseTo(truth.pose().centre().z(), within(1e-9));
            assertThat(Math.abs(org.autoid.pose.core.pose.ErrorTable.angleDiff(row.get("yaw_deg").asDouble(), truth.pose().yawDeg()))).isLessThan(0.5);
            double[] q = truth.pose().rotation().quaternion();
            assertThat(row.get("qw").asDouble()).isCloseTo(q[0], within(0.01));
            assertThat(row.get("qz").asDouble()).isCloseTo(q[3], within(0.01));
        }
    }

    @Test
    void csvHasTheSameColumns() throws Exception {
        Path out = dir.resolve("out.csv");
        Run r = run("--batch", images.resolve("f00.png").toString(), images.resolve("f01.png").toString(), "--camera", camera.toString(),
                "--pml", pml.toString(), "--format", "csv", "--out", out.toString(), "--model", "paper");
        assertThat(r.exit()).as(r.err()).isZero();
        List<String> csv = Files.readAllLines(out);
        assertThat(csv.get(0)).isEqualTo(String.join(",", KEYS));
        assertThat(csv).hasSize(3);
        assertThat(csv.get(1)).contains(",ok,");
    }

    @Test
    void aCorruptImageGetsAnErrorLineAndTheRestAreStillProcessed() throws Exception {
        Path mixed = Files.createDirectory(dir.resolve("mixed"));
        Files.copy(images.resolve("f00.png"), mixed.resolve("a.png"));
        byte[] png = Files.readAllBytes(images.resolve("f01.png"));
        Files.write(mixed.resolve("b.png"), java.util.Arrays.copyOf(png, png.length / 3)); // truncated
        Files.writeString(mixed.resolve("c.jpg"), "not a jpeg at all");
        Files.copy(images.resolve("f02.png"), mixed.resolve("d.png"));
        Path out = dir.resolve("mixed.jsonl");
        Run r = run("--batch", mixed.toString(), mixed.resolve("missing.png").toString(), "--camera", camera.toString(), "--pml", pml.toString(), "--out", out.toString());
        assertThat(r.exit()).isEqualTo(1);
        List<JsonNode> rows = lines(out);
        assertThat(rows).extracting(n -> n.get("status").asText()).containsExactly("ok", "error", "error", "ok", "error");
        assertThat(rows.get(1).get("message").asText()).contains("b.png");
        assertThat(rows.get(4).get("message").asText()).contains("missing.png");
        assertThat(r.err()).contains("5 images: 2 ok").contains("3 error");
    }

    @Test
    void badCameraFilesNameTheFieldAndExitTwo() throws Exception {
        Path bad = dir.resolve("bad-camera.json");
        Files.writeString(bad, CameraFile.toJson(CameraParams.paperRig()).replace("\"fov_x_deg\" : 40.0", "\"fov_x_deg\" : 200").replace("lens_k", "lens_kk"));
        Run r = run("--batch", images.toString(), "--camera", bad.toString(), "--pml", pml.toString());
        assertThat(r.exit()).isEqualTo(2);
        assertThat(r.err()).contains("bad-camera.json").contains("lens_kk").contains("missing key 'lens_k'");
        Files.writeString(bad, CameraFile.toJson(CameraParams.paperRig()).replace("\"height_m\" : 0.55", "\"height_m\" : -1"));
        r = run("--batch", images.toString(), "--camera", bad.toString(), "--pml", pml.toString());
        assertThat(r.exit()).isEqualTo(2);
        assertThat(r.err()).contains("height_m must be > 0");
    }

    @Test
    void aPmlWithoutLengthUnitsIsRefused() throws Exception {
        Path bad = dir.resolve("kg.pml");
        Files.writeString(bad, "<PML><MSR LABEL=\"Length\" KG=\"1\">0.10</MSR><MSR LABEL=\"Width\" M=\"1\">0.05</MSR><MSR LABEL=\"Height\" M=\"1\">0.05</MSR></PML>");
        Run r = run("--batch", images.toString(), "--camera", camera.toString(), "--pml", bad.toString());
        assertThat(r.exit()).isEqualTo(2);
        assertThat(r.err()).contains("kg.pml").contains("Length");
    }

    @Test
    void anUnwritableOutputIsABadArgumentAndLeavesNothing() {
        Path out = dir.resolve("no-such-folder").resolve("out.jsonl");
        Run r = run("--batch", images.toString(), "--camera", camera.toString(), "--pml", pml.toString(), "--out", out.toString());
        assertThat(r.exit()).isEqualTo(2);
        assertThat(r.err()).contains(out.toString());
        assertThat(Files.exists(out)).isFalse();
    }
}

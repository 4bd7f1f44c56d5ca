package org.autoid.pose.app.cli;

import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ObjectNode;
import org.autoid.pose.adapter.files.AtomicFiles;
import org.autoid.pose.adapter.files.CameraFile;
import org.autoid.pose.adapter.image.ImageFiles;
import org.autoid.pose.adapter.image.RenderedScenes;
import org.autoid.pose.app.cli.options.ExitCodes;
import org.autoid.pose.app.cli.options.UsageErrors;
import org.autoid.pose.core.geometry.CameraParams;
import org.autoid.pose.core.sim.GroundTruth;
import org.autoid.pose.core.sim.RenderedScene;
import org.autoid.pose.core.sim.SceneSpec;
import org.autoid.pose.core.sim.SceneSuites;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;

/**
 * {@code pose render --suite nominal:8,dark-polarity:2 --out DIR}: writes rendered scenes as PNG,
 * the camera file and the ground truth (JSON lines, batch keys) — test data without a camera.
 */
@Command(name = "render", mixinStandardHelpOptions = true,
        description = "Render scenes of the named suites to PNG files with camera.json and truth.jsonl.")
public final class RenderCommand implements Callable<Integer> {
    @Option(names = "--suite", split = ",", defaultValue = "nominal:8", paramLabel = "NAME[:COUNT]",
            description = "Suites and counts (default ${DEFAULT-VALUE}); suites: nominal, noisy-jpeg, small-modules, strong-tilt, gradient-shadow, motion-blur, dark-polarity, vga, clutter, empty-table.")
    List<String> suites;
    @Option(names = "--out", required = true, paramLabel = "DIR") Path out;
    @Option(names = "--seed", defaultValue = "1") long seed;
    @Spec CommandSpec cmd;

    @Override
    public Integer call() throws Exception {
        for (String s : suites) {
            String[] p = s.split(":");
            if (!SceneSuites.names().contains(p[0])) throw UsageErrors.of(cmd, "--suite: no suite '" + p[0] + "' (known: " + String.join(", ", SceneSuites.names()) + ")");
            if (p.length > 2 || (p.length == 2 && !p[1].matches("[1-9][0-9]{0,6}"))) throw UsageErrors.of(cmd, "--suite: '" + s + "' is not NAME[:COUNT]");
        }
        Files.createDirectories(out);
        ObjectMapper json = new ObjectMapper();
        StringBuilder truth = new StringBuilder();
        CameraParams camera = null;
        int n = 0;
        for (String s : suites) {
            String[] p = s.split(":");
            int count = p.length > 1 ? Integer.parseInt(p[1]) : 8;
            for (SceneSpec spec : SceneSuites.suite(p[0], count, seed)) {
                if (camera == null) camera = spec.camera();
                else if (!camera.equals(spec.camera()))
                    throw UsageErrors.of(cmd, "--suite: " + p[0] + " uses another camera than the first suite; render it into its own folder");
                RenderedScene scene = RenderedScenes.renderWithJpeg(spec);
                String name = String.format(Locale.ROOT, "scene_%03d_%s.png", n++, p[0]);
                ImageFiles.write(scene.image(), out.resolve(name));
                GroundTruth gt = scene.truth();
                if (gt == null) continue;
                ObjectNode o = json.createObjectNode();
                o.put("image", name); o.put("side_up", gt.sideUp()); o.put("side_down", gt.sideDown());
                o.put("x_m", gt.pose().centre().x()); o.put("y_m", gt.pose().centre().y()); o.put("z_m", gt.pose().centre().z());
                o.put("yaw_deg", gt.pose().yawDeg());
                o.put("u_px", gt.centreU()); o.put("v_px", gt.centreV()); o.put("angle_img_deg", gt.angleImgDeg());
                truth.append(json.writeValueAsString(o)).append('\n');
            }
        }
        if (camera != null) CameraFile.write(camera, out.resolve("camera.json"));
        AtomicFiles.writeString(out.resolve("truth.jsonl"), truth.toString());
        System.err.println("wrote " + n + " scenes, camera.json and truth.jsonl to " + out);
        return ExitCodes.OK;
    }
}

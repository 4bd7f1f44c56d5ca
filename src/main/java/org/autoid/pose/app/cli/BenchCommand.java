package org.autoid.pose.app.cli;

import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ObjectNode;
import org.autoid.pose.adapter.image.ImageFiles;
import org.autoid.pose.app.cli.batch.ImageList;
import org.autoid.pose.app.cli.options.ExitCodes;
import org.autoid.pose.app.cli.options.FrameSize;
import org.autoid.pose.app.cli.options.UsageErrors;
import org.autoid.pose.core.geometry.CameraParams;
import org.autoid.pose.core.pose.ErrorTable;
import org.autoid.pose.core.sim.SceneRenderer;
import org.autoid.pose.core.sim.SceneSpec;
import org.autoid.pose.core.sim.SceneSuites;
import org.autoid.pose.core.vision.DetectionResult;
import org.autoid.pose.core.vision.MarkerDetector;
import org.autoid.pose.core.vision.ReusableDetection;
import org.autoid.pose.core.vision.image.RgbU8;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;

/**
 * {@code pose bench [DIR | --size WxH --frames N]}: decodes or renders all frames first, then
 * times detection alone on one thread, and prints per-stage and total median / p95 and frames/s.
 */
@Command(name = "bench", mixinStandardHelpOptions = true,
        description = "Time marker detection on one core: frames from DIR, or rendered scenes of --size.")
public final class BenchCommand implements Callable<Integer> {
    @Parameters(arity = "0..1", paramLabel = "DIR", description = "Folder of PNG/JPEG/BMP frames.") Path dir;
    @Spec CommandSpec spec;
    @Option(names = "--size", defaultValue = "640x480", paramLabel = "WxH", converter = FrameSize.Converter.class,
            description = "Rendered frame size WxH (default ${DEFAULT-VALUE}).") FrameSize size;
    @Option(names = "--frames", defaultValue = "200", description = "Rendered frames (default ${DEFAULT-VALUE}).") int frames;
    @Option(names = "--rounds", defaultValue = "5", description = "Timed passes over all frames (default ${DEFAULT-VALUE}).") int rounds;
    @Option(names = "--warmup", defaultValue = "2", description = "Untimed passes first, for the JIT (default ${DEFAULT-VALUE}).") int warmup;
    @Option(names = "--seed", defaultValue = "7") long seed;
    @Option(names = "--motion-px", paramLabel = "L", description = "Render every frame with L px of motion blur in a random direction (the blur model's cost).") Double motionPx;
    @Option(names = "--json", description = "One machine-readable JSON line instead of the table.") boolean json;

    @Override
    public Integer call() throws Exception {
        List<RgbU8> imgs = new ArrayList<>();
        String source;
        if (dir != null) {
            if (!Files.isDirectory(dir)) throw UsageErrors.of(spec, dir + " is not a folder");
            for (Path p : ImageList.expand(java.util.List.of(dir))) imgs.add(ImageFiles.read(p));
            if (imgs.isEmpty()) throw UsageErrors.of(spec, dir + " holds no PNG, JPEG or BMP frames");
            source = dir.toString();
        } else {
            int w = size.width(), h = size.height();
            // The paper's rig at this size with square pixels, each box placed so its marker is in view.
            CameraParams rig = CameraParams.paperRig();
            CameraParams cam = CameraParams.of(w, h, rig.heightM(), rig.fovXDeg(), CameraParams.squarePixelFovY(rig.fovXDeg(), w, h),
                    rig.tiltXDeg(), rig.tiltYDeg(), rig.lensK());
            java.util.SplittableRandom rng = new java.util.SplittableRandom(seed);
            for (SceneSpec s : SceneSuites.suite(SceneSuites.NOMINAL, frames, seed)) {
                var side = s.pose().sideUp();
                double[] xy = SceneSuites.placeMarkerInFrame(cam, s.box(), side, s.pose().yawDeg(), rng);
                SceneSpec.Builder b = s.toBuilder().camera(cam).resting(side, xy[0], xy[1], s.pose().yawDeg());
                if (motionPx != null) b.motion(motionPx, rng.nextDouble(0, 180));
                imgs.add(SceneRenderer.render(b.build()).image());
            }
            source = "rendered " + w + "x" + h + (motionPx == null ? "" : String.format(Locale.ROOT, ", %.1f px motion blur", motionPx));
        }
        MarkerDetector det = new MarkerDetector();
        // The loop keeps nothing of a frame but its figures: the reusable result, so the timed detections allocate nothing (issue 16).
        ReusableDetection d = new ReusableDetection();
        for (int r = 0; r < warmup; r++) for (RgbU8 f : imgs) det.detect(f, d);
        int n = imgs.size() * rounds, found = 0;
        double[][] stage = new double[DetectionResult.STAGES.length][n];
        double[] total = new double[n];
        int k = 0;
        for (int r = 0; r < rounds; r++)
            for (RgbU8 f : imgs) {
                long t0 = System.nanoTime();
                det.detect(f, d);
                total[k] = (System.nanoTime() - t0) / 1e6;
                for (int i = 0; i < stage.length; i++) stage[i][k] = d.stageNanos(i) / 1e6;
                if (d.found()) found++;
                k++;
            }
        double sum = 0;
        for (double t : total) sum += t;
        double fps = 1000.0 * n / sum;
        RgbU8 first = imgs.get(0);
        if (json) {
            ObjectMapper m = new ObjectMapper();
            ObjectNode o = m.createObjectNode();
            o.put("source", source); o.put("width", first.width); o.put("height", first.height); o.put("frames", imgs.size());
            o.put("detections", n); o.put("detected_fraction", (double) found / n);
            for (int i = 0; i < stage.length; i++) {
                double[] st = ErrorTable.stats(stage[i]);
                o.put(DetectionResult.STAGES[i] + "_median_ms", st[0]); o.put(DetectionResult.STAGES[i] + "_p95_ms", st[1]);
            }
            double[] tt = ErrorTable.stats(total);
            o.put("total_median_ms", tt[0]); o.put("total_p95_ms", tt[1]); o.put("frames_per_s", fps);
            System.out.println(m.writeValueAsString(o));
        } else {
            System.out.printf(Locale.ROOT, "%s: %d frames %dx%d, %d timed detections on one thread, %.1f %% with a marker%n",
                    source, imgs.size(), first.width, first.height, n, 100.0 * found / n);
            System.out.printf(Locale.ROOT, "%-10s %10s %10s%n", "stage", "median ms", "p95 ms");
            for (int i = 0; i < stage.length; i++) {
                double[] st = ErrorTable.stats(stage[i]);
                System.out.printf(Locale.ROOT, "%-10s %10.3f %10.3f%n", DetectionResult.STAGES[i], st[0], st[1]);
            }
            double[] tt = ErrorTable.stats(total);
            System.out.printf(Locale.ROOT, "%-10s %10.3f %10.3f%nframes/s  %10.0f%n", "total", tt[0], tt[1], fps);
        }
        return ExitCodes.OK;
    }
}

package org.autoid.pose.app.cli;

import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ObjectNode;
import org.autoid.pose.adapter.camera.FolderFrameSource;
import org.autoid.pose.adapter.camera.SimulatedCamera;
import org.autoid.pose.app.cli.options.ExitCodes;
import org.autoid.pose.app.cli.options.FrameSize;
import org.autoid.pose.core.pose.ErrorTable;
import org.autoid.pose.core.sim.RenderedScene;
import org.autoid.pose.core.sim.SceneRenderer;
import org.autoid.pose.core.sim.SceneSpec;
import org.autoid.pose.core.vision.DetectionResult;
import org.autoid.pose.core.vision.image.RgbU8;
import org.autoid.pose.station.AntennaField;
import org.autoid.pose.station.BuiltStation;
import org.autoid.pose.station.CameraChoice;
import org.autoid.pose.station.FrameEvent;
import org.autoid.pose.station.ReaderChoice;
import org.autoid.pose.station.SimulatedStation;
import org.autoid.pose.station.Station;
import org.autoid.pose.station.StationBuilder;
import org.autoid.pose.station.TagResult;
import org.autoid.pose.station.TrackedPathWarmUp;

import java.io.PrintWriter;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.concurrent.atomic.AtomicLong;

/**
 * {@code pose station --bench [--size WxH] [--fps F] [--duration D] [--json]}: measures the
 * simulated station. Frames are rendered beforehand (the renderer is not what is measured) along
 * the default animation's in-field circle and played from memory at the rate through the full
 * station: simulated reader, embedded ONS/PML lookup, capture thread, slot, detection, matching,
 * event delivery. Latency = frame handed over by the source → its event made; frames/s =
 * processed frames / s.
 */
final class StationBenchCommand {
    /** The rate when {@code --fps} is not given. */
    static final double DEFAULT_FPS = 30;
    /** The measured time when {@code --duration} is not given. */
    static final Duration DEFAULT_DURATION = Duration.ofSeconds(10);

    private final FrameSize size;
    private final double rate;
    private final Duration duration;
    private final boolean json;
    private final int fullFrameEvery;

    StationBenchCommand(FrameSize size, double rate, Duration duration, boolean json, int fullFrameEvery) {
        this.fullFrameEvery = fullFrameEvery;
        this.size = size;
        this.rate = rate;
        this.duration = duration;
        this.json = json;
    }

    int run(PrintWriter out) throws Exception {
        int w = size.width(), h = size.height();
        SceneSpec scene = SimulatedStation.scene(w, h, 2);
        var anim = SimulatedStation.defaultAnimation(AntennaField.DEFAULT);
        int n = 45;
        List<RgbU8> frames = new ArrayList<>();
        long r0 = System.nanoTime();
        for (int i = 0; i < n; i++) {
            SimulatedCamera.Placement p = anim.apply(9.0 * i / n);
            RenderedScene r = SceneRenderer.render(scene.toBuilder().resting(p.side(), p.x(), p.y(), p.yawDeg()).seed(i + 1).build());
            frames.add(r.image());
        }
        double renderMs = (System.nanoTime() - r0) / 1e6 / n;
        CameraChoice prerendered = owned -> FolderFrameSource.ofImages(frames, rate, true);
        List<double[]> samples = new java.util.concurrent.CopyOnWriteArrayList<>();
        AtomicBoolean measuring = new AtomicBoolean();
        AtomicLong ok = new AtomicLong(), all = new AtomicLong();
        double secs;
        Station.Stats s0, s1;
        long cpu0, cpu1;
        var os = (com.sun.management.OperatingSystemMXBean) java.lang.management.ManagementFactory.getOperatingSystemMXBean();
        try (BuiltStation built = new StationBuilder(prerendered).reader(ReaderChoice.simulator()).cameraParams(scene.camera())
                .settings(b -> b.fullFrameEvery(fullFrameEvery)).build()) {
            Station st = built.station();
            st.addListener(e -> {
                if (e instanceof FrameEvent f && measuring.get()) {
                    var t = f.frame().timings();
                    // Columns 4..7: the detector's own stages (gray, threshold, label, localize), to see where a frame's time goes.
                    long[] stages = f.frame().detection() == null ? new long[DetectionResult.STAGES.length] : f.frame().detection().stageNanos();
                    // Column 8: of the detection, the change grid and arrival check before the search.
                    double[] row = new double[5 + DetectionResult.STAGES.length];
                    row[0] = t.latencyMs(); row[1] = t.detectMs(); row[2] = t.poseMs(); row[3] = t.regionsOnly() ? 1 : 0;
                    row[4 + DetectionResult.STAGES.length] = t.changeMs();
                    for (int i = 0; i < stages.length && i < DetectionResult.STAGES.length; i++) row[4 + i] = stages[i] / 1e6;
                    samples.add(row);
                    all.incrementAndGet();
                    if (!f.results().isEmpty() && f.results().get(0).status() == TagResult.Status.OK) ok.incrementAndGet();
                }
            });
            // steady state, as a station running for minutes has it: the tracked path compiled (C2) before the clock starts
            TrackedPathWarmUp.run(st.config().detector(), TrackedPathWarmUp.FRAMES);
            st.start();
            Thread.sleep(2000); // warm-up: JIT, reader connection, lookup
            s0 = st.stats();
            cpu0 = os.getProcessCpuTime();
            long t0 = System.nanoTime();
            measuring.set(true);
            Thread.sleep(duration.toMillis());
            measuring.set(false);
            long t1 = System.nanoTime();
            cpu1 = os.getProcessCpuTime();
            s1 = st.stats();
            secs = (t1 - t0) / 1e9;
        }
        double[] l = ErrorTable.stats(column(samples, 0)), dt = ErrorTable.stats(column(samples, 1)), ps = ErrorTable.stats(column(samples, 2));
        // Tracked frames (only the regions around the last markers searched) apart from whole-frame searches.
        double[] dTracked = ErrorTable.stats(column(samples, 1, 1)), dWhole = ErrorTable.stats(column(samples, 1, 0));
        int changeCol = 4 + DetectionResult.STAGES.length;
        double[] changeTracked = ErrorTable.stats(column(samples, changeCol, 1));
        List<double[]> trackedRows = samples.stream().filter(r -> r[3] == 1).toList();
        double[] searchTracked = ErrorTable.stats(trackedRows.isEmpty() ? new double[] {Double.NaN}
                : trackedRows.stream().mapToDouble(r -> r[1] - r[changeCol]).toArray());
        long tracked = trackedRows.size();
        double trackedFraction = samples.isEmpty() ? 0 : (double) tracked / samples.size();
        double processedFps = (s1.processed() - s0.processed()) / secs, capturedFps = (s1.captured() - s0.captured()) / secs;
        long dropped = s1.dropped() - s0.dropped();
        double cores = (cpu1 - cpu0) / 1e9 / secs;
        if (json) {
            ObjectNode o = new ObjectMapper().createObjectNode();
            o.put("width", w); o.put("height", h); o.put("fps_requested", rate); o.put("seconds", secs);
            o.put("captured_fps", capturedFps); o.put("processed_fps", processedFps); o.put("dropped", dropped);
            o.put("latency_median_ms", l[0]); o.put("latency_p95_ms", l[1]);
            o.put("detect_median_ms", dt[0]); o.put("detect_p95_ms", dt[1]); o.put("pose_median_ms", ps[0]); o.put("pose_p95_ms", ps[1]);
            o.put("ok_fraction", all.get() == 0 ? 0 : (double) ok.get() / all.get()); o.put("cpu_cores_used", cores);
            o.put("render_ms_per_frame", renderMs);
            o.put("full_frame_every", fullFrameEvery); o.put("jit_warmup_frames", TrackedPathWarmUp.FRAMES); o.put("tracked_fraction", trackedFraction);
            o.put("detect_tracked_median_ms", dTracked[0]); o.put("detect_tracked_p95_ms", dTracked[1]);
            o.put("detect_full_median_ms", dWhole[0]); o.put("detect_full_p95_ms", dWhole[1]);
            for (int i = 0; i < DetectionResult.STAGES.length; i++)
                o.put("detect_tracked_" + DetectionResult.STAGES[i] + "_median_ms", ErrorTable.stats(column(samples, 4 + i, 1))[0]);
            o.put("detect_tracked_change_median_ms", changeTracked[0]); o.put("detect_tracked_search_median_ms", searchTracked[0]);
            out.println(new ObjectMapper().writeValueAsString(o));
        } else {
            out.printf(Locale.ROOT, "station bench: %dx%d simulated frames at %.0f fps requested, %.1f s measured (after the tracked path followed %d times and 2 s), %d processors%n",
                    w, h, rate, secs, TrackedPathWarmUp.FRAMES, Runtime.getRuntime().availableProcessors());
            out.printf(Locale.ROOT, "frames/s    captured %.1f  processed %.1f  dropped %d  (poses ok %.1f %%)%n", capturedFps, processedFps,
                    dropped, all.get() == 0 ? 0.0 : 100.0 * ok.get() / all.get());
            out.printf(Locale.ROOT, "%-22s %10s %10s%n", "", "median ms", "p95 ms");
            out.printf(Locale.ROOT, "%-22s %10.2f %10.2f%n", "latency capture->event", l[0], l[1]);
            out.printf(Locale.ROOT, "%-22s %10.2f %10.2f%n", "  detect", dt[0], dt[1]);
            out.printf(Locale.ROOT, "%-22s %10.3f %10.3f   (%.0f %% of frames; whole frame every %d)%n", "    tracked frames", dTracked[0], dTracked[1], 100 * trackedFraction, fullFrameEvery);
            StringBuilder stages = new StringBuilder();
            for (int i = 0; i < DetectionResult.STAGES.length; i++)
                stages.append(String.format(Locale.ROOT, "  %s %.3f", DetectionResult.STAGES[i], ErrorTable.stats(column(samples, 4 + i, 1))[0]));
            out.printf(Locale.ROOT, "%-22s%s   (medians, ms)%n", "      stages", stages);
            out.printf(Locale.ROOT, "%-22s %10.3f %10.3f   (change grid and arrival check, before the search)%n", "      change", changeTracked[0], changeTracked[1]);
            out.printf(Locale.ROOT, "%-22s %10.3f %10.3f   (the region search around the tracks)%n", "      search", searchTracked[0], searchTracked[1]);
            out.printf(Locale.ROOT, "%-22s %10.3f %10.3f%n", "    whole-frame search", dWhole[0], dWhole[1]);
            out.printf(Locale.ROOT, "%-22s %10.2f %10.2f%n", "  match+pose", ps[0], ps[1]);
            out.printf(Locale.ROOT, "cpu         %.2f cores used by the process (render beforehand: %.1f ms/frame, not counted)%n", cores, renderMs);
        }
        out.flush();
        return ExitCodes.OK;
    }

    /** Column c of the rows whose flag (column 3) is {@code flag}. */
    private static double[] column(List<double[]> rows, int c, int flag) {
        return column(rows.stream().filter(r -> r[3] == flag).toList(), c);
    }

    private static double[] column(List<double[]> rows, int c) {
        double[] v = new double[rows.size()];
        for (int i = 0; i < v.length; i++) v[i] = rows.get(i)[c];
        return v.length == 0 ? new double[] {Double.NaN} : v;
    }
}

package org.autoid.pose.app.cli;

import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ObjectNode;
import org.autoid.pose.adapter.camera.FolderFrameSource;
import org.autoid.pose.adapter.camera.FrameSource;
import org.autoid.pose.adapter.camera.FrameSourceException;
import org.autoid.pose.adapter.camera.SimulatedCamera;
import org.autoid.pose.adapter.camera.WebcamFrameSource;
import org.autoid.pose.adapter.files.CameraFile;
import org.autoid.pose.adapter.ons.OnsResolver;
import org.autoid.pose.adapter.ons.StaticOnsTable;
import org.autoid.pose.adapter.reader.BriReader;
import org.autoid.pose.adapter.reader.BriReaderConfig;
import org.autoid.pose.adapter.reader.TagReader;
import org.autoid.pose.adapter.reader.sim.BriSimulator;
import org.autoid.pose.adapter.reader.sim.SimTag;
import org.autoid.pose.core.autoid.Epc;
import org.autoid.pose.core.geometry.CameraParams;
import org.autoid.pose.core.pose.ErrorTable;
import org.autoid.pose.core.sim.RenderedScene;
import org.autoid.pose.core.sim.SceneRenderer;
import org.autoid.pose.core.sim.SceneSpec;
import org.autoid.pose.core.vision.image.RgbU8;
import org.autoid.pose.station.CameraEvent;
import org.autoid.pose.station.EpcisWriter;
import org.autoid.pose.station.FrameEvent;
import org.autoid.pose.station.ObjectInfoEvent;
import org.autoid.pose.station.ReaderEvent;
import org.autoid.pose.station.SimulatedStation;
import org.autoid.pose.station.Station;
import org.autoid.pose.station.StationConfig;
import org.autoid.pose.station.StationEvent;
import org.autoid.pose.station.StationJson;
import org.autoid.pose.station.TagArrivedEvent;
import org.autoid.pose.station.TagDepartedEvent;
import org.autoid.pose.station.TagResult;
import picocli.CommandLine.ArgGroup;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Spec;

import java.io.IOException;
import java.io.PrintWriter;
import java.io.Writer;
import java.net.URI;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.concurrent.atomic.AtomicLong;

/**
 * {@code pose --station [source] [reader] ...}: the live loop, one JSON line per tag per processed
 * frame on stdout (the batch's keys, then timings); device, lookup and reader events one line
 * each on stderr. {@code --bench} measures the simulated station instead.
 */
@Command(name = "station", mixinStandardHelpOptions = true, sortOptions = false,
        description = {"The live station: reader -> ONS/PML -> camera -> marker -> pose, as JSON lines.",
                "Without a camera or reader option everything is simulated (--sim).",
                "Exit 0 when stopped by --count/--duration/end of frames, 1 on a device failure, 2 for bad arguments."})
public final class StationCommand implements java.util.concurrent.Callable<Integer> {

    static final class SourceChoice {
        @Option(names = "--camera-device", paramLabel = "N", description = "Webcam N (webcam-capture; needs libv4l-0 on Linux).") Integer device;
        @Option(names = "--frames", paramLabel = "DIR", description = "Image files (a folder, in name order, looping unless --once).") Path frames;
        @Option(names = {"--camera-url", "--mjpeg"}, paramLabel = "URL", description = "IP camera: http(s)://... MJPEG, rtsp://... H.264/H.265/MJPEG (GStreamer).") URI mjpeg;
        @Option(names = "--camera-pipeline", paramLabel = "PIPELINE", description = "GStreamer pipeline giving the frames, e.g. \"v4l2src device=/dev/video0 ! image/jpeg,width=1280,height=720 ! jpegdec\".") String pipeline;
        @Option(names = "--sim", description = "Simulated camera and reader sharing one scene (the default).") boolean sim;
        @Option(names = "--list-cameras", description = "List the webcams and exit.") boolean listCameras;
    }

    @ArgGroup(exclusive = true) SourceChoice source = new SourceChoice();
    @Option(names = "--camera-credentials", paramLabel = "FILE", description = "IP camera user:password file (chmod 600); else the URL's user-info or POSE_CAMERA_USERNAME/POSE_CAMERA_PASSWORD.") Path cameraCredentials;
    @Option(names = "--rtsp-transport", defaultValue = "tcp", paramLabel = "tcp|udp", description = "RTSP transport (default ${DEFAULT-VALUE}).") String rtspTransport;

    @Option(names = "--reader", paramLabel = "PORT|sim", description = "BRI reader on a serial port, or 'sim' (the default).") String reader;
    @Option(names = "--reader-tcp", paramLabel = "HOST[:PORT]", description = "BRI reader over TCP (port 2189 by default).") String readerTcp;
    @Option(names = "--epc", paramLabel = "EPC", description = "The simulated reader's tag (default: the sample box, urn:epc:id:gid:95100000.12345.1).") String epc;
    @Option(names = "--camera", paramLabel = "FILE", description = "Camera JSON (geometry.md). Default: the paper's rig at --size.") Path camera;
    @Option(names = "--size", defaultValue = "320x240", paramLabel = "WxH", description = "Simulated / webcam frame size (default ${DEFAULT-VALUE}).") String size;
    @Option(names = "--fps", defaultValue = "15", description = "Rate of the simulated camera and of --frames (default ${DEFAULT-VALUE}; --bench: 30).") double fps;
    @Option(names = "--once", description = "--frames: play the folder once, then stop.") boolean once;
    @Option(names = "--model", defaultValue = "exact", description = "Camera model: exact (default) or paper.") String model;
    @Option(names = "--ons-server", paramLabel = "HOST:PORT", description = "ONS over DNS (NAPTR) at this server.") String onsServer;
    @Option(names = "--ons-root", defaultValue = "onsepc.com", description = "ONS root domain (default ${DEFAULT-VALUE}).") String onsRoot;
    @Option(names = "--ons-table", paramLabel = "FILE", description = "Static ONS table (default: the one in the jar).") Path onsTable;
    @Option(names = "--lookup-timeout", defaultValue = "5s", converter = DurationConverter.class, description = "ONS+PML lookup timeout (default ${DEFAULT-VALUE}).") Duration lookupTimeout;
    @Option(names = "--period", defaultValue = "250ms", converter = DurationConverter.class, description = "Reader poll period (default ${DEFAULT-VALUE}).") Duration period;
    @Option(names = "--epcis", paramLabel = "FILE", description = "Also append each pose as an EPCIS 2.0 JSON-LD ObjectEvent line to FILE.") Path epcis;
    @Option(names = "--read-point", defaultValue = EpcisWriter.DEFAULT_READ_POINT, description = "EPCIS readPoint id (default ${DEFAULT-VALUE}).") String readPoint;
    @Option(names = "--biz-step", description = "EPCIS bizStep (e.g. inspecting); omitted by default.") String bizStep;
    @Option(names = "--count", paramLabel = "N", description = "Stop after N processed frames.") Integer count;
    @Option(names = "--duration", converter = DurationConverter.class, description = "Stop after this long (e.g. 10s).") Duration duration;
    @Option(names = "--quiet", description = "No device/lookup lines on stderr.") boolean quiet;
    @Option(names = "--bench", description = "Measure the simulated station: end-to-end latency and frames/s at --size and --fps for --duration.") boolean bench;
    @Option(names = "--json", description = "--bench: one JSON line instead of the table.") boolean json;

    @Spec CommandSpec spec;

    @Override
    public Integer call() throws Exception {
        PrintWriter err = spec.commandLine().getErr();
        if (source.listCameras) {
            try {
                List<String> cams = WebcamFrameSource.listDevices();
                if (cams.isEmpty()) err.println("pose station: no camera found");
                cams.forEach(spec.commandLine().getOut()::println);
                spec.commandLine().getOut().flush();
                return cams.isEmpty() ? PoseCommand.EXIT_SOME_FAILED : PoseCommand.EXIT_OK;
            } catch (FrameSourceException e) {
                err.println("pose station: " + e.getMessage());
                return PoseCommand.EXIT_SOME_FAILED;
            }
        }
        int w, h;
        try {
            int[] wh = parseSize(size);
            w = wh[0];
            h = wh[1];
            if (count != null && count < 1) throw new IllegalArgumentException("--count must be >= 1");
            if (fps < 0) throw new IllegalArgumentException("--fps must be >= 0");
            if (!model.equals("exact") && !model.equals("paper")) throw new IllegalArgumentException("--model is exact or paper, not " + model);
            if (reader != null && readerTcp != null) throw new IllegalArgumentException("--reader and --reader-tcp exclude each other");
            if (onsServer != null && onsTable != null) throw new IllegalArgumentException("--ons-server and --ons-table exclude each other");
            if (epc != null) epc = Epc.parse(epc).toHex();
        } catch (IllegalArgumentException e) {
            err.println("pose station: " + e.getMessage());
            return PoseCommand.EXIT_USAGE;
        }
        if (bench) return bench(w, h, err);

        boolean simCamera = source.device == null && source.frames == null && source.mjpeg == null && source.pipeline == null;
        boolean simReader = readerTcp == null && (reader == null || reader.equalsIgnoreCase("sim"));
        List<AutoCloseable> owned = new ArrayList<>();
        StationConfig cfg;
        try {
            CameraParams cam = camera != null ? CameraFile.read(camera) : null;
            if (cam != null && simCamera) { w = cam.width(); h = cam.height(); }
            SimulatedStation simStation = null;
            FrameSource src;
            if (simCamera) {
                SceneSpec scene = SimulatedStation.scene(w, h, 2);
                if (cam != null) scene = scene.toBuilder().camera(cam).build();
                simStation = new SimulatedStation(scene, fps, org.autoid.pose.station.AntennaField.DEFAULT,
                        epc != null ? epc : SimulatedStation.SAMPLE_EPC_HEX, SimulatedCamera.Placement.none());
                simStation.animate(SimulatedStation.defaultAnimation(org.autoid.pose.station.AntennaField.DEFAULT));
                owned.add(simStation);
                src = simStation.camera();
                cam = simStation.cameraParams();
            } else {
                if (cam == null) {
                    cam = SimulatedStation.scene(w, h, 0).camera();
                    if (!quiet) err.println("pose station: no --camera file: assuming the paper's rig at " + w + "x" + h);
                }
                if (source.frames != null) src = FolderFrameSource.of(source.frames, fps, !once);
                else if (source.mjpeg != null) src = org.autoid.pose.adapter.camera.CameraUrl.open(source.mjpeg, cameraCredentials,
                        org.autoid.pose.adapter.camera.GstFrameSource.Transport.valueOf(rtspTransport.toUpperCase(java.util.Locale.ROOT)));
                else if (source.pipeline != null) src = org.autoid.pose.adapter.camera.GstFrameSource.pipeline(source.pipeline);
                else src = WebcamFrameSource.open(source.device, w, h);
            }
            TagReader tr;
            if (readerTcp != null) tr = BriReader.tcp(readerTcp, BriReaderConfig.defaults());
            else if (!simReader) tr = BriReader.serial(reader);
            else if (simStation != null) tr = simStation.newInProcessReader();
            else {
                // A real camera with the simulated reader: the tag is always in the field.
                BriSimulator bs = new BriSimulator();
                bs.setTags(List.of(SimTag.of(epc != null ? epc : SimulatedStation.SAMPLE_EPC_HEX, 1)));
                owned.add(bs);
                tr = bs.newInProcessReader(BriReaderConfig.defaults());
            }
            OnsResolver ons = onsServer != null ? OnsResolver.dns(OnsResolver.parseServer(onsServer), Duration.ofSeconds(2), onsRoot)
                    : onsTable != null ? StaticOnsTable.load(onsTable) : StaticOnsTable.embedded();
            cfg = StationConfig.builder(src, tr, cam).paperModel(model.equals("paper")).ons(ons)
                    .lookupTimeout(lookupTimeout).pollPeriod(period)
                    .startupWait(source.frames != null && once ? lookupTimeout.plusSeconds(1) : Duration.ZERO).build();
        } catch (FrameSourceException e) {
            err.println("pose station: " + e.getMessage());
            closeAll(owned);
            return PoseCommand.EXIT_SOME_FAILED;
        } catch (IOException | RuntimeException e) {
            err.println("pose station: " + e.getMessage());
            closeAll(owned);
            return PoseCommand.EXIT_USAGE;
        }
        return run(cfg, owned, err);
    }

    private int run(StationConfig cfg, List<AutoCloseable> owned, PrintWriter err) throws Exception {
        Station st = new Station(cfg);
        Writer epcisOut = null;
        EpcisWriter ew = null;
        if (epcis != null) {
            try {
                epcisOut = Files.newBufferedWriter(epcis, StandardCharsets.UTF_8, java.nio.file.StandardOpenOption.CREATE,
                        java.nio.file.StandardOpenOption.APPEND);
            } catch (IOException e) {
                err.println("pose station: cannot write --epcis " + epcis + ": " + e.getMessage());
                closeAll(owned);
                cfg.source().close();
                cfg.reader().close();
                return PoseCommand.EXIT_USAGE;
            }
            ew = new EpcisWriter(epcisOut, readPoint, bizStep);
        }
        final EpcisWriter epcisWriter = ew; // fed below, so the file holds exactly the printed frames' poses
        PrintWriter out = spec.commandLine().getOut();
        CountDownLatch done = new CountDownLatch(1);
        AtomicLong frames = new AtomicLong();
        AtomicBoolean deviceFailed = new AtomicBoolean();
        double tol = cfg.moduleTolerance();
        st.addListener(e -> {
            if (e instanceof FrameEvent f) {
                if (count != null && frames.get() >= count) return;
                for (ObjectNode line : StationJson.lines(f, tol)) out.println(StationJson.toLine(line));
                out.flush();
                if (epcisWriter != null) epcisWriter.onEvent(f);
                if (count != null && frames.incrementAndGet() >= count) done.countDown();
            } else {
                if (e instanceof CameraEvent c && c.state() == CameraEvent.State.ENDED) {
                    if (!c.message().contains("frames sent")) deviceFailed.set(true);
                    done.countDown();
                }
                String line = describe(e);
                if (line != null && !quiet) {
                    err.println("pose station: " + line);
                    err.flush();
                }
            }
        });
        Thread hook = new Thread(st::stop, "station-shutdown");
        Runtime.getRuntime().addShutdownHook(hook);
        try {
            st.start();
            if (duration != null) done.await(duration.toMillis(), TimeUnit.MILLISECONDS);
            else done.await();
        } finally {
            st.stop();
            closeAll(owned);
            if (ew != null) {
                ew.close();
                epcisOut.close();
            }
            try {
                Runtime.getRuntime().removeShutdownHook(hook);
            } catch (IllegalStateException ignored) {
                // shutting down
            }
        }
        if (ew != null && ew.failure() != null) {
            err.println("pose station: writing " + epcis + " failed: " + ew.failure().getMessage());
            return PoseCommand.EXIT_SOME_FAILED;
        }
        if (!quiet) {
            Station.Stats s = st.stats();
            err.println(String.format(Locale.ROOT, "pose station: %d frames captured, %d processed, %d dropped (latest frame wins), %d camera errors",
                    s.captured(), s.processed(), s.dropped(), s.frameErrors()));
        }
        err.flush();
        if (deviceFailed.get()) return PoseCommand.EXIT_SOME_FAILED;
        return count != null && frames.get() < count && duration == null ? PoseCommand.EXIT_SOME_FAILED : PoseCommand.EXIT_OK;
    }

    static String describe(StationEvent e) {
        if (e instanceof CameraEvent c) {
            return switch (c.state()) {
                case STREAMING -> "camera streaming (" + c.source() + ")";
                case FRAME_ERROR -> "bad frame: " + c.message();
                case LOST -> "camera lost: " + c.message();
                case ENDED -> "camera ended: " + c.message();
            };
        }
        if (e instanceof ReaderEvent r) return r.readError().isEmpty() ? "reader " + r.status() : "reader read failed: " + r.readError();
        if (e instanceof TagArrivedEvent a) return "tag arrived: " + a.epc().map(Epc::toPureUri).orElse(a.tag().epcHex());
        if (e instanceof TagDepartedEvent d) return "tag departed: " + d.lastSeen().epcHex();
        if (e instanceof ObjectInfoEvent o) {
            return o.ok() ? String.format(Locale.ROOT, "lookup %s: %s (%.0f ms)", o.epcHex(), o.info().get().dimensions(), o.lookupMs())
                    : "lookup failed: " + o.error();
        }
        return null;
    }

    private static void closeAll(List<AutoCloseable> owned) {
        for (AutoCloseable c : owned) {
            try {
                c.close();
            } catch (Exception ignored) {
                // best effort
            }
        }
    }

    static int[] parseSize(String s) {
        String[] wh = s.toLowerCase(Locale.ROOT).split("x");
        try {
            if (wh.length == 2) {
                int w = Integer.parseInt(wh[0].trim()), h = Integer.parseInt(wh[1].trim());
                if (w >= 16 && h >= 16 && w <= 8192 && h <= 8192) return new int[] {w, h};
            }
        } catch (NumberFormatException ignored) {
            // below
        }
        throw new IllegalArgumentException("--size must be WxH, e.g. 640x480 (was " + s + ")");
    }

    /**
     * Frames are rendered beforehand (the renderer is not what is measured) along the default
     * animation's in-field circle and played from memory at --fps through the full station:
     * simulated reader, embedded ONS/PML lookup, capture thread, slot, detection, matching, event
     * delivery. Latency = frame handed over by the source → its event made; frames/s = processed frames / s.
     */
    private int bench(int w, int h, PrintWriter err) throws Exception {
        double rate = spec.commandLine().getParseResult().hasMatchedOption("--fps") ? fps : 30;
        Duration d = duration != null ? duration : Duration.ofSeconds(10);
        SceneSpec scene = SimulatedStation.scene(w, h, 2);
        var anim = SimulatedStation.defaultAnimation(org.autoid.pose.station.AntennaField.DEFAULT);
        int n = 45;
        List<RgbU8> frames = new ArrayList<>();
        long r0 = System.nanoTime();
        for (int i = 0; i < n; i++) {
            SimulatedCamera.Placement p = anim.apply(9.0 * i / n);
            RenderedScene r = SceneRenderer.render(scene.toBuilder().resting(p.side(), p.x(), p.y(), p.yawDeg()).seed(i + 1).build());
            frames.add(r.image());
        }
        double renderMs = (System.nanoTime() - r0) / 1e6 / n;
        BriSimulator bs = new BriSimulator();
        bs.setTags(List.of(SimTag.of(SimulatedStation.SAMPLE_EPC_HEX, 1)));
        FrameSource src = FolderFrameSource.ofImages(frames, rate, true);
        Station st = new Station(StationConfig.builder(src, bs.newInProcessReader(BriReaderConfig.defaults()), scene.camera()).build());
        List<double[]> samples = new java.util.concurrent.CopyOnWriteArrayList<>();
        AtomicBoolean measuring = new AtomicBoolean();
        AtomicLong ok = new AtomicLong(), all = new AtomicLong();
        st.addListener(e -> {
            if (e instanceof FrameEvent f && measuring.get()) {
                FrameEventTimes.add(samples, f);
                all.incrementAndGet();
                if (!f.results().isEmpty() && f.results().get(0).status() == TagResult.Status.OK) ok.incrementAndGet();
            }
        });
        var os = (com.sun.management.OperatingSystemMXBean) java.lang.management.ManagementFactory.getOperatingSystemMXBean();
        st.start();
        Thread.sleep(2000); // warm-up: JIT, reader connection, lookup
        Station.Stats s0 = st.stats();
        long cpu0 = os.getProcessCpuTime(), t0 = System.nanoTime();
        measuring.set(true);
        Thread.sleep(d.toMillis());
        measuring.set(false);
        long t1 = System.nanoTime(), cpu1 = os.getProcessCpuTime();
        Station.Stats s1 = st.stats();
        st.stop();
        bs.close();
        double secs = (t1 - t0) / 1e9;
        double[] lat = column(samples, 0), det = column(samples, 1), pose = column(samples, 2);
        double[] l = ErrorTable.stats(lat), dt = ErrorTable.stats(det), ps = ErrorTable.stats(pose);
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
            spec.commandLine().getOut().println(new ObjectMapper().writeValueAsString(o));
        } else {
            PrintWriter out = spec.commandLine().getOut();
            out.printf(Locale.ROOT, "station bench: %dx%d simulated frames at %.0f fps requested, %.1f s measured (after 2 s warm-up), %d processors%n",
                    w, h, rate, secs, Runtime.getRuntime().availableProcessors());
            out.printf(Locale.ROOT, "frames/s    captured %.1f  processed %.1f  dropped %d  (poses ok %.1f %%)%n", capturedFps, processedFps,
                    dropped, all.get() == 0 ? 0.0 : 100.0 * ok.get() / all.get());
            out.printf(Locale.ROOT, "%-22s %10s %10s%n", "", "median ms", "p95 ms");
            out.printf(Locale.ROOT, "%-22s %10.2f %10.2f%n", "latency capture->event", l[0], l[1]);
            out.printf(Locale.ROOT, "%-22s %10.2f %10.2f%n", "  detect", dt[0], dt[1]);
            out.printf(Locale.ROOT, "%-22s %10.2f %10.2f%n", "  match+pose", ps[0], ps[1]);
            out.printf(Locale.ROOT, "cpu         %.2f cores used by the process (render beforehand: %.1f ms/frame, not counted)%n", cores, renderMs);
            out.flush();
        }
        return PoseCommand.EXIT_OK;
    }

    private static double[] column(List<double[]> rows, int c) {
        double[] v = new double[rows.size()];
        for (int i = 0; i < v.length; i++) v[i] = rows.get(i)[c];
        return v.length == 0 ? new double[] {Double.NaN} : v;
    }

    private static final class FrameEventTimes {
        static void add(List<double[]> samples, FrameEvent f) {
            var t = f.frame().timings();
            samples.add(new double[] {t.latencyMs(), t.detectMs(), t.poseMs()});
        }
    }

}

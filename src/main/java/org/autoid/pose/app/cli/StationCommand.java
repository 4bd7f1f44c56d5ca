package org.autoid.pose.app.cli;

import com.fasterxml.jackson.databind.node.ObjectNode;
import org.autoid.pose.adapter.camera.FrameSourceException;
import org.autoid.pose.adapter.camera.WebcamFrameSource;
import org.autoid.pose.adapter.reader.BriReaderConfig;
import org.autoid.pose.app.cli.options.CameraModelKind;
import org.autoid.pose.app.cli.options.CameraOptions;
import org.autoid.pose.app.cli.options.DurationConverter;
import org.autoid.pose.app.cli.options.ExitCodes;
import org.autoid.pose.app.cli.options.OnsOptions;
import org.autoid.pose.app.cli.options.ReaderOptions;
import org.autoid.pose.app.cli.options.StopOptions;
import org.autoid.pose.app.cli.options.UsageErrors;
import org.autoid.pose.core.autoid.Epc;
import org.autoid.pose.core.geometry.CameraParams;
import org.autoid.pose.core.vision.region.RegionSearch;
import org.autoid.pose.station.BuiltStation;
import org.autoid.pose.station.CameraEvent;
import org.autoid.pose.station.EpcisWriter;
import org.autoid.pose.station.FrameEvent;
import org.autoid.pose.station.ObjectInfoEvent;
import org.autoid.pose.station.ReaderEvent;
import org.autoid.pose.station.SimulatedStation;
import org.autoid.pose.station.Station;
import org.autoid.pose.station.StationBuilder;
import org.autoid.pose.station.StationEvent;
import org.autoid.pose.station.StationJson;
import org.autoid.pose.station.TagArrivedEvent;
import org.autoid.pose.station.TagDepartedEvent;
import org.autoid.pose.station.TagBindingEvent;
import org.autoid.pose.station.CameraChoice;
import org.autoid.pose.core.track.AntennaZones;
import org.autoid.pose.app.cli.options.TableOptions;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;

import java.io.IOException;
import java.io.PrintWriter;
import java.io.Writer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.concurrent.atomic.AtomicLong;

/**
 * {@code pose --station [source] [reader] ...}: the live loop, one JSON line per tag per processed
 * frame on stdout (the batch's keys, then timings); device, lookup and reader events one line
 * each on stderr. {@code --bench} measures the simulated station instead ({@link StationBenchCommand}).
 */
@Command(name = "station", mixinStandardHelpOptions = true, sortOptions = false,
        description = {"The live station: reader -> ONS/PML -> camera -> marker -> pose, as JSON lines.",
                "Without a camera or reader option everything is simulated (--sim).",
                "Exit 0 when stopped by --count/--duration/end of frames, 1 on a device failure, 2 for bad arguments."})
public final class StationCommand implements java.util.concurrent.Callable<Integer> {

    @Mixin CameraOptions cameraOptions;
    @Mixin ReaderOptions readerOptions;
    @Option(names = "--epc", paramLabel = "EPC", description = "The simulated reader's tag (default: the sample box, urn:epc:id:gid:95100000.12345.1).") String epc;
    @Option(names = "--model", defaultValue = "exact", converter = CameraModelKind.Converter.class, description = "Camera model: exact (default) or paper.") CameraModelKind model;
    @Mixin OnsOptions onsOptions;
    @Option(names = "--lookup-timeout", defaultValue = "5s", converter = DurationConverter.class, description = "ONS+PML lookup timeout (default ${DEFAULT-VALUE}).") Duration lookupTimeout;
    @Option(names = "--epcis", paramLabel = "FILE", description = "Also append each pose as an EPCIS 2.0 JSON-LD ObjectEvent line to FILE.") Path epcis;
    @Option(names = "--read-point", defaultValue = EpcisWriter.DEFAULT_READ_POINT, description = "EPCIS readPoint id (default ${DEFAULT-VALUE}).") String readPoint;
    @Option(names = "--biz-step", description = "EPCIS bizStep (e.g. inspecting); omitted by default.") String bizStep;
    @Mixin StopOptions stop;
    @Mixin TableOptions table;
    @Option(names = "--quiet", description = "No device/lookup lines on stderr.") boolean quiet;
    @Option(names = "--bench", description = "Measure the simulated station: end-to-end latency and frames/s at --size and --fps for --duration.") boolean bench;
    @Option(names = "--json", description = "--bench: one JSON line instead of the table.") boolean json;
    @Mixin org.autoid.pose.app.cli.options.MqttStationOptions site; // (issue 14) --mqtt URL ...: also publish to the site
    @Option(names = "--full-frame-every", paramLabel = "N", defaultValue = "" + RegionSearch.DEFAULT_FULL_FRAME_EVERY,
            description = "Search the whole frame every N frames, in between only around the last markers; 1 = every frame whole (default ${DEFAULT-VALUE}).") int fullFrameEvery;

    @Spec CommandSpec spec;

    @Override
    public Integer call() throws Exception {
        PrintWriter err = spec.commandLine().getErr();
        if (cameraOptions.listCameras()) return listCameras(err);
        String epcHex;
        try {
            epcHex = epc != null ? Epc.parse(epc).toHex() : SimulatedStation.SAMPLE_EPC_HEX;
        } catch (IllegalArgumentException e) {
            throw UsageErrors.of(spec, "--epc: " + e.getMessage());
        }
        if (fullFrameEvery < 1) throw UsageErrors.of(spec, "--full-frame-every must be at least 1, not " + fullFrameEvery);
        table.check(cameraOptions.simulated());
        if (bench && table.boxes() != null) {
            return new TableBenchCommand(cameraOptions.size(), cameraOptions.fpsGiven() ? cameraOptions.fps() : StationBenchCommand.DEFAULT_FPS,
                    stop.duration(), table.script(), table.zones(), readerOptions.period(), json, fullFrameEvery).run(spec.commandLine().getOut(), err);
        }
        if (bench) {
            return new StationBenchCommand(cameraOptions.size(), cameraOptions.fpsGiven() ? cameraOptions.fps() : StationBenchCommand.DEFAULT_FPS,
                    stop.duration() != null ? stop.duration() : StationBenchCommand.DEFAULT_DURATION, json, fullFrameEvery).run(spec.commandLine().getOut());
        }
        CameraParams cam = cameraOptions.cameraParams();
        if (cam == null && !cameraOptions.simulated()) {
            cam = SimulatedStation.scene(cameraOptions.size().width(), cameraOptions.size().height(), 0).camera();
            if (!quiet) err.println("pose station: no --camera file: assuming the paper's rig at " + cameraOptions.size());
        }
        Duration startupWait = cameraOptions.folderOnce() ? lookupTimeout.plusSeconds(1) : Duration.ZERO;
        // Issue 13: several simulated boxes, antenna zones (the reader then asks for the zones' antennas).
        AntennaZones zones = table.zones();
        CameraChoice camera = table.boxes() == null ? cameraOptions.choice(cam)
                : new CameraChoice.SimulatedTableRig(cameraOptions.size().width(), cameraOptions.size().height(), cameraOptions.fps(), cam,
                        table.script(), zones);
        BriReaderConfig readerConfig = zones.isEmpty() ? BriReaderConfig.defaults()
                : BriReaderConfig.defaults().withAntennas(List.copyOf(zones.zones().keySet()));
        StationBuilder builder = new StationBuilder(camera).cameraParams(cam)
                .reader(readerOptions.choice(readerConfig, epcHex)).ons(onsOptions.choice())
                .settings(b -> b.paperModel(model.paper()).lookupTimeout(lookupTimeout).pollPeriod(readerOptions.period()).startupWait(startupWait)
                        .antennaZones(zones).fullFrameEvery(fullFrameEvery));
        BuiltStation built;
        try {
            built = builder.build();
        } catch (FrameSourceException e) {
            err.println("pose station: " + e.getMessage());
            return ExitCodes.SOME_FAILED;
        } catch (IOException | RuntimeException e) {
            throw UsageErrors.of(spec, e.getMessage());
        }
        try (built) {
            return run(built.station(), err);
        }
    }

    private int listCameras(PrintWriter err) {
        try {
            List<String> cams = WebcamFrameSource.listDevices();
            if (cams.isEmpty()) err.println("pose station: no camera found");
            cams.forEach(spec.commandLine().getOut()::println);
            spec.commandLine().getOut().flush();
            return cams.isEmpty() ? ExitCodes.SOME_FAILED : ExitCodes.OK;
        } catch (FrameSourceException e) {
            err.println("pose station: " + e.getMessage());
            return ExitCodes.SOME_FAILED;
        }
    }

    private int run(Station st, PrintWriter err) throws Exception {
        Writer epcisOut = null;
        EpcisWriter ew = null;
        if (epcis != null) {
            try {
                epcisOut = Files.newBufferedWriter(epcis, StandardCharsets.UTF_8, java.nio.file.StandardOpenOption.CREATE,
                        java.nio.file.StandardOpenOption.APPEND);
            } catch (IOException e) {
                throw UsageErrors.of(spec, "cannot write --epcis " + epcis + ": " + e.getMessage());
            }
            ew = new EpcisWriter(epcisOut, readPoint, bizStep, st.config().moduleTolerance());
        }
        final EpcisWriter epcisWriter = ew; // fed below, so the file holds exactly the printed frames' poses
        PrintWriter out = spec.commandLine().getOut();
        CountDownLatch done = new CountDownLatch(1);
        AtomicLong frames = new AtomicLong();
        AtomicBoolean deviceFailed = new AtomicBoolean();
        double tol = st.config().moduleTolerance();
        st.addListener(e -> {
            if (e instanceof FrameEvent f) {
                if (stop.reached(frames.get())) return;
                for (ObjectNode line : StationJson.lines(f, tol)) out.println(StationJson.toLine(line));
                out.flush();
                if (epcisWriter != null) epcisWriter.onEvent(f);
                if (stop.reached(frames.incrementAndGet())) done.countDown();
            } else {
                if (e instanceof CameraEvent c && c.state() == CameraEvent.State.ENDED) {
                    if (!c.message().contains("frames sent")) deviceFailed.set(true);
                    done.countDown();
                }
                if (e instanceof TagBindingEvent b) {
                    if (!quiet) {
                        err.println(bindingLine(b));
                        err.flush();
                    }
                    return;
                }
                String line = describe(e);
                if (line != null && !quiet) {
                    err.println("pose station: " + line);
                    err.flush();
                }
            }
        });
        org.autoid.pose.site.StationLink uplink = SiteUplink.open(site, st, spec, err, quiet); // null without --mqtt
        Runnable stopAll = () -> {
            st.stop();
            if (uplink != null) uplink.close(); // delivers what is queued, then a clean offline status
        };
        try (ShutdownHook h = ShutdownHook.install("station-shutdown", stopAll)) {
            st.start();
            stop.await(done);
        } finally {
            stopAll.run();
            if (ew != null) {
                ew.close();
                epcisOut.close();
            }
        }
        if (ew != null && ew.failure() != null) {
            err.println("pose station: writing " + epcis + " failed: " + ew.failure().getMessage());
            return ExitCodes.SOME_FAILED;
        }
        if (!quiet) {
            Station.Stats s = st.stats();
            err.println(String.format(Locale.ROOT, "pose station: %d frames captured, %d processed, %d dropped (latest frame wins), %d camera errors",
                    s.captured(), s.processed(), s.dropped(), s.frameErrors()));
        }
        err.flush();
        if (deviceFailed.get()) return ExitCodes.SOME_FAILED;
        return stop.count() != null && frames.get() < stop.count() && stop.duration() == null ? ExitCodes.SOME_FAILED : ExitCodes.OK;
    }

    /** A binding event as one JSON line on stderr (issue 13): event, time, epc, track_id, bound_by, reason. */
    static String bindingLine(TagBindingEvent b) {
        ObjectNode o = new com.fasterxml.jackson.databind.ObjectMapper().createObjectNode();
        o.put("event", b.kind());
        o.put("time", b.time().toString());
        String uri;
        try {
            uri = Epc.fromHex(b.epcHex()).toPureUri();
        } catch (RuntimeException x) {
            uri = b.epcHex();
        }
        o.put("epc", uri);
        o.put("track_id", b.trackId());
        if (b.boundBy() == null) o.putNull("bound_by");
        else o.put("bound_by", b.boundBy());
        o.put("reason", b.reason());
        return StationJson.toLine(o);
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
        if (e instanceof TagArrivedEvent a) return "tag arrived: " + a.epc().map(Epc::toPureUri).orElse(a.tag().epcHex() + " (unknown scheme)");
        if (e instanceof TagDepartedEvent d)
            return "tag departed: " + d.lastSeen().epcHex() + (TagDepartedEvent.DEPARTED.equals(d.reason()) ? "" : " (" + d.reason() + ")");
        if (e instanceof ObjectInfoEvent o) {
            return o.ok() ? String.format(Locale.ROOT, "lookup %s: %s (%.0f ms)", o.epcHex(), o.info().get().dimensions(), o.lookupMs())
                    : "lookup failed: " + o.error();
        }
        return null;
    }
}

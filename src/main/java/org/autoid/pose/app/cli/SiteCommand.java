package org.autoid.pose.app.cli;

import com.fasterxml.jackson.databind.node.ObjectNode;
import org.autoid.pose.adapter.mqtt.EmbeddedBroker;
import org.autoid.pose.adapter.mqtt.MosquittoBroker;
import org.autoid.pose.adapter.mqtt.MqttCredentials;
import org.autoid.pose.adapter.mqtt.MqttLink;
import org.autoid.pose.adapter.mqtt.MqttUrl;
import org.autoid.pose.adapter.mqtt.SeqFile;
import org.autoid.pose.app.cli.options.DurationConverter;
import org.autoid.pose.app.cli.options.ExitCodes;
import org.autoid.pose.app.cli.options.MqttOptions;
import org.autoid.pose.core.site.Conflict;
import org.autoid.pose.core.site.SiteLayout;
import org.autoid.pose.core.site.SitePose;
import org.autoid.pose.site.SiteAggregator;
import org.autoid.pose.site.SiteBench;
import org.autoid.pose.site.SiteEpcis;
import org.autoid.pose.site.SiteListener;
import org.autoid.pose.site.SiteMessages;
import org.autoid.pose.site.SimulatedSite;
import org.autoid.pose.site.StationLink;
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
import java.nio.file.StandardOpenOption;
import java.time.Duration;
import java.time.Instant;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.function.Consumer;

/**
 * {@code pose site}: the site aggregator (one live pose per box from every station over MQTT),
 * {@code --sim} (N generated stations and the aggregator in one JVM), {@code --bench}.
 */
@Command(name = "site", mixinStandardHelpOptions = true, sortOptions = false,
        description = {"The site: every station's poses over an MQTT broker, fused into one site pose per box.",
                "Prints one line per object update (--json: the retained objects/{epc} JSON); station states, conflicts and garbage on stderr.",
                "Without --mqtt an embedded broker (Moquette, MQTT 3.1.1) is started on loopback for the demo.",
                "Exit 0 when stopped by --duration or Ctrl-C, 1 on a failure, 2 for bad arguments."})
public final class SiteCommand implements java.util.concurrent.Callable<Integer> {
    @Mixin MqttOptions mqtt = new MqttOptions();
    @Option(names = "--epcis", paramLabel = "FILE", description = "Append each site pose as an EPCIS 2.0 ObjectEvent line (readPoint the station, bizLocation the site).") Path epcis;
    @Option(names = "--json", description = "One JSON line per object update (and per conflict); --bench: one JSON line of figures.") boolean json;
    @Option(names = "--sim", description = "Also run --stations generated stations (no rendering) on a grid with a conveyor through their fields.") boolean sim;
    @Option(names = "--bench", description = "Measure: --stations generators at --fps through the broker to the aggregator for --duration.") boolean bench;
    @Option(names = "--stations", paramLabel = "N", defaultValue = "4", description = "--sim/--bench: stations (default ${DEFAULT-VALUE}).") int stations;
    @Option(names = "--boxes", paramLabel = "N", description = "--sim/--bench: boxes on the conveyor (default: stations/2 + 1).") Integer boxes;
    @Option(names = "--fps", paramLabel = "F", description = "--sim/--bench: frames per second per station (default 15; --bench 30).") Double fps;
    @Option(names = "--duration", converter = DurationConverter.class, description = "Stop after this long (--bench default 20s).") Duration duration;
    @Option(names = "--broker-restart", description = "--bench: kill the bench's own mosquitto (SIGKILL) half-way and start it again.") boolean brokerRestart;

    @Spec CommandSpec spec;

    @Override
    public Integer call() throws Exception {
        PrintWriter err = spec.commandLine().getErr();
        MqttUrl url;
        MqttLink.Version version;
        String site;
        MqttCredentials cred;
        try {
            url = mqtt.url();
            version = mqtt.version();
            site = mqtt.site();
            cred = mqtt.credentials(System.getenv());
            if ((sim || bench) && stations < 1) throw new IllegalArgumentException("--stations must be >= 1");
            if (fps != null && !(fps > 0)) throw new IllegalArgumentException("--fps must be > 0");
            if (sim && bench) throw new IllegalArgumentException("--sim and --bench exclude each other");
            if (brokerRestart && !bench) throw new IllegalArgumentException("--broker-restart goes with --bench");
            if (brokerRestart && url != null) throw new IllegalArgumentException("--broker-restart needs the bench's own broker (leave out --mqtt)");
        } catch (IllegalArgumentException | IOException e) {
            throw org.autoid.pose.app.cli.options.UsageErrors.of(spec, e.getMessage());
        }
        Consumer<String> log = line -> {
            synchronized (err) {
                err.println("pose site: " + line);
                err.flush();
            }
        };
        if (bench) return bench(url, version, log, err);

        EmbeddedBroker embedded = null;
        if (url == null) {
            embedded = EmbeddedBroker.start();
            url = embedded.url();
            version = MqttLink.Version.V3;
            log.accept("no --mqtt: embedded broker (Moquette, MQTT 3.1.1, demo only) at " + url
                    + "; stations join with --mqtt " + url + " --mqtt-version 3");
        }
        Writer epcisOut = null;
        SiteEpcis ew = null;
        if (epcis != null) {
            try {
                epcisOut = Files.newBufferedWriter(epcis, StandardCharsets.UTF_8, StandardOpenOption.CREATE, StandardOpenOption.APPEND);
            } catch (IOException e) {
                err.println("pose site: cannot write --epcis " + epcis + ": " + e.getMessage());
                if (embedded != null) embedded.close();
                return ExitCodes.USAGE;
            }
            ew = new SiteEpcis(epcisOut, site);
        }
        SiteAggregator agg = new SiteAggregator(new SiteAggregator.Config(url, cred, version, site, null, 100, true, null, 0), log);
        agg.addListener(new Printer(spec.commandLine().getOut(), log, ew));
        SimulatedSite simSite = null;
        Path simState = null;
        CountDownLatch stop = new CountDownLatch(1);
        try (ShutdownHook h = ShutdownHook.install("site-shutdown", stop::countDown)) {
            agg.start();
            if (sim) {
                simState = Files.createTempDirectory("pose-site-sim");
                SiteLayout layout = SimulatedSite.layout(stations);
                List<StationLink> links = new ArrayList<>();
                for (SiteLayout.StationSpot s : layout.stations()) {
                    links.add(new StationLink(new StationLink.Config(url, cred, version, site, s.id(), s.pose(), StationLink.DEFAULT_QUEUE,
                            SeqFile.open(simState.resolve(s.id() + ".seq"), 1024), null, null, 0), line -> {}));
                }
                simSite = new SimulatedSite(layout, links, boxes != null ? boxes : stations / 2 + 1, 0.2, fps != null ? fps : 15);
                log.accept("simulating " + simSite);
                simSite.start();
            }
            if (duration != null) stop.await(duration.toMillis(), TimeUnit.MILLISECONDS);
            else stop.await();
        } finally {
            if (simSite != null) simSite.close();
            agg.close();
            if (embedded != null) embedded.close();
            if (epcisOut != null) epcisOut.close();
        }
        SiteAggregator.Stats s = agg.stats();
        log.accept(String.format(Locale.ROOT, "%d messages: %d events, %d tag lines, %d duplicates dropped, %d garbage, %d object updates, %d conflicts, %d objects",
                s.received(), s.events(), s.tags(), s.duplicates(), s.garbage(), s.objectUpdates(), s.conflicts(), agg.objects().size()));
        if (ew != null && ew.failure() != null) {
            err.println("pose site: writing " + epcis + " failed: " + ew.failure().getMessage());
            return ExitCodes.SOME_FAILED;
        }
        return ExitCodes.OK;
    }

    /** Object updates on stdout; conflicts and station states on stderr (conflicts of one pair at most once a second). */
    private final class Printer implements SiteListener {
        private final PrintWriter out;
        private final Consumer<String> log;
        private final SiteEpcis epcisWriter;
        private final Map<String, Long> lastText = new ConcurrentHashMap<>();

        Printer(PrintWriter out, Consumer<String> log, SiteEpcis ew) {
            this.out = out;
            this.log = log;
            this.epcisWriter = ew;
        }

        @Override
        public void objectUpdated(SitePose p) {
            if (epcisWriter != null) epcisWriter.write(p);
            if (json) {
                synchronized (out) {
                    out.println(SiteMessages.text(SiteMessages.object(p)));
                    out.flush();
                }
            } else if (throttle("obj " + p.epc())) {
                synchronized (out) {
                    out.printf(Locale.ROOT, "%s  x %.4f m  y %.4f m  z %.4f m  yaw %.2f°  side %d up  seen by %s  (%s)%n", p.epc(), p.x(), p.y(),
                            p.z(), p.yawDeg(), p.sideUp(), String.join(",", p.seenBy()), Instant.ofEpochMilli(p.timeMs()));
                    out.flush();
                }
            }
        }

        @Override
        public void conflict(Conflict c) {
            String text = String.format(Locale.ROOT, "conflict on %s: station %s and station %s disagree by %.1f mm, %.2f°%s",
                    c.epc(), c.a().station(), c.b().station(), c.distanceM() * 1000, c.yawDiffDeg(),
                    c.sideDiffers() ? " and side up (" + c.a().sideUp() + " vs " + c.b().sideUp() + ")" : "");
            if (throttle("conflict " + c.epc() + " " + c.a().station() + " " + c.b().station())) log.accept(text);
            if (json) {
                ObjectNode o = SiteMessages.newObject();
                o.put("conflict", c.epc());
                o.putArray("stations").add(c.a().station()).add(c.b().station());
                o.put("distance_mm", Math.round(c.distanceM() * 1e4) / 10.0);
                o.put("yaw_diff_deg", Math.round(c.yawDiffDeg() * 100) / 100.0);
                o.putArray("side_up").add(c.a().sideUp()).add(c.b().sideUp());
                o.put("time", Instant.ofEpochMilli(Math.max(c.a().timeMs(), c.b().timeMs())).toString());
                synchronized (out) {
                    out.println(SiteMessages.text(o));
                    out.flush();
                }
            }
        }

        @Override
        public void stationState(String station, String state, Instant time, long overflowed) {
            log.accept("station " + station + " " + state + (overflowed > 0 ? " (" + overflowed + " messages lost to its full queue)" : ""));
        }

        private boolean throttle(String key) {
            long now = System.nanoTime();
            Long last = lastText.get(key);
            if (last != null && now - last < 1_000_000_000L) return false;
            lastText.put(key, now);
            return true;
        }
    }

    private int bench(MqttUrl url, MqttLink.Version version, Consumer<String> log, PrintWriter err) throws Exception {
        double rate = fps != null ? fps : 30;
        Duration d = duration != null ? duration : Duration.ofSeconds(20);
        MosquittoBroker own = null;
        EmbeddedBroker embedded = null;
        Path tmp = Files.createTempDirectory("pose-site-bench");
        try {
            if (url == null) {
                var exe = MosquittoBroker.find();
                if (exe.isPresent()) {
                    try (var s = new java.net.ServerSocket(0, 1, java.net.InetAddress.getLoopbackAddress())) {
                        own = new MosquittoBroker(exe.get(), tmp.resolve("broker"), s.getLocalPort(), null);
                    }
                    own.start();
                    url = own.url();
                    version = MqttLink.Version.V5;
                } else {
                    if (brokerRestart) {
                        err.println("pose site: --broker-restart needs mosquitto (Debian package mosquitto), not installed");
                        return ExitCodes.USAGE;
                    }
                    embedded = EmbeddedBroker.start();
                    url = embedded.url();
                    version = MqttLink.Version.V3;
                    log.accept("mosquitto not installed: measuring the embedded Moquette instead");
                }
            }
            SiteBench.Result r = SiteBench.run(url, version, own, stations, rate, d, brokerRestart, boxes != null ? boxes : stations / 2 + 1,
                    tmp.resolve("seq"), log);
            PrintWriter out = spec.commandLine().getOut();
            if (json) {
                ObjectNode o = SiteMessages.newObject();
                // NaN (no latency sample, e.g. a run shorter than the warm-up; no broker CPU) is not JSON: null
                java.util.function.BiConsumer<String, Double> num = (k, v) -> { if (Double.isFinite(v)) o.put(k, v); else o.putNull(k); };
                o.put("stations", r.stations()); o.put("fps", r.fps()); o.put("seconds", r.seconds());
                o.put("sent", r.sent()); o.put("received", r.receivedOnce()); o.put("lost", r.lost());
                o.put("duplicates_after_dedup", r.duplicatesAfterDedup()); o.put("duplicates_dropped", r.duplicatesDropped());
                num.accept("msgs_per_s", r.msgsPerSecond()); num.accept("latency_median_ms", r.latencyMedianMs()); num.accept("latency_p95_ms", r.latencyP95Ms());
                num.accept("latency_max_ms", r.latencyMaxMs()); num.accept("cpu_stations_cores", r.cpuStations()); num.accept("cpu_aggregator_cores", r.cpuAggregator());
                num.accept("cpu_broker_cores", r.cpuBroker()); num.accept("cpu_process_cores", r.cpuProcess()); o.put("broker", r.broker());
                o.put("broker_restarted", r.brokerRestarted()); o.put("overflowed", r.overflowed());
                num.accept("load_1m_before", r.load1Before()); num.accept("load_1m_after", r.load1After());
                o.put("processors", Runtime.getRuntime().availableProcessors());
                out.println(SiteMessages.text(o));
            } else {
                out.printf(Locale.ROOT, "site bench: %d generated stations (no rendering) x %.0f events/s for %.1f s through %s%s; %d processors, load %.2f -> %.2f%n",
                        r.stations(), r.fps(), r.seconds(), r.broker(), r.brokerRestarted() ? " (killed and restarted half-way)" : "",
                        Runtime.getRuntime().availableProcessors(), r.load1Before(), r.load1After());
                out.printf(Locale.ROOT, "messages   sent %d  received once %d  lost %d  duplicates after dedup %d  (dropped as duplicates %d; queue overflow %d)%n",
                        r.sent(), r.receivedOnce(), r.lost(), r.duplicatesAfterDedup(), r.duplicatesDropped(), r.overflowed());
                out.printf(Locale.ROOT, "rate       %.0f msgs/s received%n", r.msgsPerSecond());
                out.printf(Locale.ROOT, "latency    event time -> aggregator: median %.2f ms  p95 %.2f ms  max %.1f ms (first %d s left out)%n",
                        r.latencyMedianMs(), r.latencyP95Ms(), r.latencyMaxMs(), SiteBench.WARM_UP.toSeconds());
                out.printf(Locale.ROOT, "cpu        stations %.2f cores  aggregator %.2f  broker %s  (whole JVM %.2f)%n", r.cpuStations(), r.cpuAggregator(),
                        Double.isNaN(r.cpuBroker()) ? "n/a" : String.format(Locale.ROOT, "%.2f", r.cpuBroker()), r.cpuProcess());
            }
            out.flush();
            return r.lost() == 0 && r.duplicatesAfterDedup() == 0 ? ExitCodes.OK : ExitCodes.SOME_FAILED;
        } finally {
            if (own != null) own.close();
            if (embedded != null) embedded.close();
        }
    }
}

package org.autoid.pose.site;

import org.autoid.pose.adapter.mqtt.MosquittoBroker;
import org.autoid.pose.adapter.mqtt.MqttLink;
import org.autoid.pose.adapter.mqtt.MqttUrl;
import org.autoid.pose.adapter.mqtt.SeqFile;
import org.autoid.pose.core.site.SiteLayout;

import java.io.IOException;
import java.lang.management.ManagementFactory;
import java.lang.management.ThreadMXBean;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.time.Instant;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.HashMap;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.function.Consumer;

/**
 * {@code pose site --bench}: N generated stations ({@link SimulatedSite}, no rendering) publish
 * through the broker to one aggregator in this JVM. Counts every message by (station, seq):
 * sent, received once, lost, received more than once after dedup; latency from the event's time
 * (stamped when the generator made it) to the aggregator having handled it; CPU of the stations'
 * threads, the aggregator's and the broker's (when the bench started it). Optionally kills the
 * broker (SIGKILL) half-way and starts it again.
 */
public final class SiteBench {
    /** Latencies of the first 10 s are left out: on a loaded machine the JIT needs that long to compile the message path (every message is still counted). */
    public static final Duration WARM_UP = Duration.ofSeconds(10);

    public record Result(int stations, double fps, double seconds, long sent, long receivedOnce, long lost, long duplicatesAfterDedup,
                         long duplicatesDropped, double msgsPerSecond, double latencyMedianMs, double latencyP95Ms, double latencyMaxMs,
                         double cpuStations, double cpuAggregator, double cpuBroker, double cpuProcess, boolean brokerRestarted,
                         long overflowed, String broker, double load1Before, double load1After) {}

    private SiteBench() {}

    public static Result run(MqttUrl url, MqttLink.Version version, MosquittoBroker ownBroker, int n, double fps, Duration d,
                             boolean restartBroker, int boxes, Path stateDir, Consumer<String> log) throws IOException, InterruptedException {
        if (restartBroker && ownBroker == null) throw new IllegalArgumentException("--broker-restart needs the bench's own broker (no --mqtt)");
        double load0 = loadAverage();
        String site = "bench-" + Long.toString(System.currentTimeMillis(), 36);
        ExecutorService aggNetty = Executors.newCachedThreadPool(named("bench-agg-netty-"));
        ExecutorService stNetty = Executors.newCachedThreadPool(named("bench-st-netty-"));
        Map<String, Set<Long>> got = new HashMap<>();
        long[] lat = new long[(int) Math.min(50_000_000L, (long) (n * fps * (d.toSeconds() + 5) * 1.5) + 1000)];
        AtomicInteger nLat = new AtomicInteger();
        long[] dupAfter = {0};
        long[] warmEnd = {Long.MAX_VALUE};

        SiteAggregator agg = new SiteAggregator(SiteAggregator.Config.of(url, site).withVersion(version).withNetty(aggNetty, 1), log);
        agg.addListener(new SiteListener() {
            @Override
            public void accepted(String station, long seq, Instant t, boolean tag) {
                Instant now = Instant.now(); // the generator stamped t with Instant.now() too (µs on Linux)
                long us = (now.getEpochSecond() - t.getEpochSecond()) * 1_000_000 + (now.getNano() - t.getNano()) / 1000;
                synchronized (got) {
                    if (!got.computeIfAbsent(station, k -> new HashSet<>()).add(seq)) dupAfter[0]++;
                }
                if (t.toEpochMilli() >= warmEnd[0]) {
                    int i = nLat.getAndIncrement();
                    if (i < lat.length) lat[i] = us;
                }
            }
        });
        agg.start();
        if (!agg.link().awaitConnected(Duration.ofSeconds(60))) throw new IOException("aggregator could not connect to " + url);

        SiteLayout layout = SimulatedSite.layout(n);
        List<StationLink> links = new ArrayList<>();
        Files.createDirectories(stateDir);
        for (SiteLayout.StationSpot s : layout.stations()) {
            links.add(new StationLink(new StationLink.Config(url, null, version, site, s.id(), s.pose(), StationLink.DEFAULT_QUEUE,
                    SeqFile.open(stateDir.resolve(site + "-" + s.id() + ".seq"), 4096), null, stNetty, 1), line -> {}));
        }
        SimulatedSite sim = new SimulatedSite(layout, links, Math.max(1, boxes), 0.2, fps);
        ThreadMXBean tmx = ManagementFactory.getThreadMXBean();
        var os = (com.sun.management.OperatingSystemMXBean) ManagementFactory.getOperatingSystemMXBean();
        double broker0 = ownBroker != null ? ownBroker.cpuSeconds() : Double.NaN, brokerBeforeKill = 0;
        sim.startConnected(Duration.ofSeconds(120));
        warmEnd[0] = System.currentTimeMillis() + WARM_UP.toMillis();
        long cpu0 = os.getProcessCpuTime(), t0 = System.nanoTime();
        boolean restarted = false;
        if (restartBroker) {
            Thread.sleep(d.toMillis() / 2);
            brokerBeforeKill = ownBroker.cpuSeconds() - broker0;
            log.accept("killing the broker (SIGKILL) and starting it again");
            ownBroker.kill();
            ownBroker.start();
            broker0 = ownBroker.cpuSeconds();
            restarted = true;
            Thread.sleep(d.toMillis() - d.toMillis() / 2);
        } else {
            Thread.sleep(d.toMillis());
        }
        sim.stopClock();
        double secs = (System.nanoTime() - t0) / 1e9;
        long sent = 0;
        for (StationLink l : links) sent += l.published();
        // let everything queued arrive, then count
        long deadline = System.nanoTime() + Duration.ofSeconds(60).toNanos();
        while (System.nanoTime() < deadline && countGot(got) < sent) Thread.sleep(20);
        double cpuSt = threadCpu(tmx, "mqtt-outbox-", "site-sim-clock", "bench-st-netty-");
        double cpuAgg = threadCpu(tmx, "bench-agg-netty-", "mqtt-in-");
        if (System.getenv("POSE_BENCH_THREADS") != null) {
            for (var ti : tmx.getThreadInfo(tmx.getAllThreadIds())) {
                if (ti != null && tmx.getThreadCpuTime(ti.getThreadId()) > 5_000_000L) {
                    log.accept(String.format(java.util.Locale.ROOT, "thread %-40s %.2f s", ti.getThreadName(), tmx.getThreadCpuTime(ti.getThreadId()) / 1e9));
                }
            }
        }
        double cpuProc = (os.getProcessCpuTime() - cpu0) / 1e9;
        double cpuBroker = ownBroker != null ? brokerBeforeKill + ownBroker.cpuSeconds() - broker0 : Double.NaN;
        long overflowed = 0;
        long receivedOnce = 0;
        for (StationLink l : links) {
            overflowed += l.stats().overflowed();
            Set<Long> s;
            synchronized (got) {
                s = got.getOrDefault(l.config().station(), Set.of());
                for (long q = l.firstSeq(); q <= l.lastSeq() && q >= 0; q++) if (s.contains(q)) receivedOnce++;
            }
        }
        long dropped = agg.stats().duplicates();
        sim.close();
        agg.close();
        aggNetty.shutdownNow();
        stNetty.shutdownNow();
        int m = Math.min(nLat.get(), lat.length);
        long[] l = Arrays.copyOf(lat, m);
        Arrays.sort(l);
        double med = m == 0 ? Double.NaN : l[m / 2] / 1000.0, p95 = m == 0 ? Double.NaN : l[(int) Math.min(m - 1, Math.ceil(0.95 * m) - 1)] / 1000.0;
        double max = m == 0 ? Double.NaN : l[m - 1] / 1000.0;
        return new Result(n, fps, secs, sent, receivedOnce, sent - receivedOnce, dupAfter[0], dropped, receivedOnce / secs, med, p95, max,
                cpuSt / secs, cpuAgg / secs, cpuBroker / secs, cpuProc / secs, restarted, overflowed,
                ownBroker != null ? ownBroker.toString() : url.toString(), load0, loadAverage());
    }

    private static long countGot(Map<String, Set<Long>> got) {
        synchronized (got) {
            long c = 0;
            for (Set<Long> s : got.values()) c += s.size();
            return c;
        }
    }

    private static double threadCpu(ThreadMXBean tmx, String... prefixes) {
        long ns = 0;
        for (var ti : tmx.getThreadInfo(tmx.getAllThreadIds())) {
            if (ti == null) continue;
            for (String p : prefixes) {
                if (ti.getThreadName().startsWith(p)) {
                    long c = tmx.getThreadCpuTime(ti.getThreadId());
                    if (c > 0) ns += c;
                    break;
                }
            }
        }
        return ns / 1e9;
    }

    private static java.util.concurrent.ThreadFactory named(String prefix) {
        AtomicInteger i = new AtomicInteger();
        return r -> {
            Thread t = new Thread(r, prefix + i.incrementAndGet());
            t.setDaemon(true);
            return t;
        };
    }

    /** The 1-minute load average (Linux), or NaN. */
    public static double loadAverage() {
        try {
            return Double.parseDouble(Files.readString(Path.of("/proc/loadavg")).split(" ")[0]);
        } catch (IOException | RuntimeException e) {
            return ManagementFactory.getOperatingSystemMXBean().getSystemLoadAverage();
        }
    }
}

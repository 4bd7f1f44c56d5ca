package org.autoid.pose.app.cli;

import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ObjectNode;
import org.autoid.pose.adapter.camera.Frame;
import org.autoid.pose.adapter.camera.FrameSource;
import org.autoid.pose.adapter.camera.FrameSourceException;
import org.autoid.pose.adapter.camera.SimulatedTableCamera;
import org.autoid.pose.adapter.image.Jpeg;
import org.autoid.pose.adapter.ons.StaticOnsTable;
import org.autoid.pose.app.cli.options.ExitCodes;
import org.autoid.pose.app.cli.options.FrameSize;
import org.autoid.pose.core.geometry.Pose;
import org.autoid.pose.core.pose.ErrorTable;
import org.autoid.pose.core.sim.SceneSpec;
import org.autoid.pose.core.sim.TableScript;
import org.autoid.pose.core.track.AntennaZones;
import org.autoid.pose.station.FrameEvent;
import org.autoid.pose.station.SimulatedStation;
import org.autoid.pose.station.SimulatedTable;
import org.autoid.pose.station.Station;
import org.autoid.pose.station.StationConfig;
import org.autoid.pose.station.TagArrivedEvent;
import org.autoid.pose.station.TagResult;

import java.io.IOException;
import java.io.PrintWriter;
import java.time.Duration;
import java.time.Instant;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.stream.IntStream;

/**
 * {@code station --bench --boxes N [--same-class] [--antennas N]} (issue 13): the demo script's
 * frames are rendered beforehand (held as JPEG q95, decoded at grab like a camera's) and played at
 * {@code --fps} through the whole station, the simulated reader following the script frame by
 * frame; every frame event is scored against the script's truth: box-frames with the marker in
 * view, correct poses (right EPC, ≤ 2 mm, ≤ 1°) once the EPC is bound, swaps (an ok pose under an
 * EPC at another box's place), the ambiguous share, frames from the arrival's read to the first
 * pose, the tracker's cost per frame, end-to-end latency.
 */
final class TableBenchCommand {
    private final FrameSize size;
    private final double fps;
    private final Duration duration;
    private final TableScript.Options opts;
    private final AntennaZones zones;
    private final Duration pollPeriod; // --period: the reader poll period (the binder waits up to one poll for a read)
    private final boolean json;
    private final int fullFrameEvery; // --full-frame-every: a new box's marker is found by the next whole-frame search

    TableBenchCommand(FrameSize size, double fps, Duration duration, TableScript.Options opts, AntennaZones zones, Duration pollPeriod, boolean json,
                      int fullFrameEvery) {
        this.fullFrameEvery = fullFrameEvery;
        this.pollPeriod = pollPeriod;
        this.size = size;
        this.fps = fps;
        this.duration = duration;
        this.opts = opts;
        this.zones = zones;
        this.json = json;
    }

    int run(PrintWriter out, PrintWriter err) throws Exception {
        SceneSpec scene = SimulatedStation.scene(size.width(), size.height(), 2);
        TableScript script = TableScript.demo(opts, scene.camera().heightM());
        double cycle = script.cycleS();
        // A duration shorter than the script plays its middle, all boxes on the table (the speed case); else whole cycles.
        double start = duration != null && duration.toMillis() / 1000.0 < cycle ? Math.max(0, script.actors().stream()
                .mapToDouble(TableScript.Actor::arriveS).max().orElse(0) + 0.5) : 0;
        double span = duration == null ? 3 * cycle : Math.min(cycle - start, duration.toMillis() / 1000.0);
        int n = (int) Math.ceil(span * fps);
        byte[][] jpeg = new byte[n][];
        SimulatedTableCamera.Rendered[] truth = new SimulatedTableCamera.Rendered[n];
        long r0 = System.nanoTime();
        int frames = (int) Math.min(n, Math.ceil(Math.min(span, cycle) * fps)); // one cycle is rendered, then repeated
        IntStream.range(0, frames).parallel().forEach(i -> {
            SimulatedTableCamera.Rendered r = SimulatedTableCamera.render(scene.toBuilder().seed(i + 1).build(), script, start + i / fps);
            try {
                jpeg[i] = Jpeg.encode(r.image(), 95);
            } catch (IOException e) {
                throw new java.io.UncheckedIOException(e);
            }
            truth[i] = new SimulatedTableCamera.Rendered(null, r.states(), r.boxes());
        });
        for (int i = frames; i < n; i++) {
            jpeg[i] = jpeg[i % frames];
            truth[i] = truth[i % frames];
        }
        double renderS = (System.nanoTime() - r0) / 1e9;
        SimulatedTable table = new SimulatedTable(scene, script, zones, fps);
        Map<Long, SimulatedTableCamera.Rendered> bySeq = new ConcurrentHashMap<>();
        Map<Long, long[]> clocks = new ConcurrentHashMap<>();
        Played src = new Played(jpeg, truth, fps, table, bySeq, clocks);
        Station st = new Station(StationConfig.builder(src, table.newInProcessReader(), scene.camera()).ons(StaticOnsTable.embedded())
                .antennaZones(zones).pollPeriod(pollPeriod).fullFrameEvery(fullFrameEvery).build());
        Score score = new Score();
        CountDownLatch ended = new CountDownLatch(1);
        st.addListener(e -> {
            if (e instanceof FrameEvent f) {
                SimulatedTableCamera.Rendered t = bySeq.remove(f.frame().seq());
                if (t != null) score.frame(f, t, clocks.remove(f.frame().seq()));
            } else if (e instanceof org.autoid.pose.station.TagBindingEvent b) {
                score.binding(b);
            } else if (e instanceof TagArrivedEvent a) {
                score.arrived(a.tag().epcHex(), a.tag().time());
            } else if (e instanceof org.autoid.pose.station.TagDepartedEvent d) {
                score.departed(d.lastSeen().epcHex());
            } else if (e instanceof org.autoid.pose.station.CameraEvent c && c.state() == org.autoid.pose.station.CameraEvent.State.ENDED) {
                ended.countDown();
            }
        });
        long t0 = System.nanoTime();
        st.start();
        ended.await((long) (span * 3 + 60), TimeUnit.SECONDS);
        st.stop();
        table.close();
        double secs = (System.nanoTime() - t0) / 1e9;
        score.report(out, json, size, fps, secs, renderS, frames, opts, zones, pollPeriod, fullFrameEvery, st.stats());
        return ExitCodes.OK;
    }

    /** Plays the pre-rendered frames at the rate, moving the simulated reader's tags with the script. */
    private static final class Played implements FrameSource {
        private final byte[][] jpeg;
        private final SimulatedTableCamera.Rendered[] truth;
        private final long periodNanos;
        private final SimulatedTable table;
        private final Map<Long, SimulatedTableCamera.Rendered> bySeq;
        /** Per frame: when the reader's tags were moved to it, and when it was stamped (System.nanoTime). */
        private final Map<Long, long[]> clocks;
        private long next = -1, seq;
        private volatile boolean closed;

        Played(byte[][] jpeg, SimulatedTableCamera.Rendered[] truth, double fps, SimulatedTable table, Map<Long, SimulatedTableCamera.Rendered> bySeq,
               Map<Long, long[]> clocks) {
            this.clocks = clocks;
            this.jpeg = jpeg;
            this.truth = truth;
            this.periodNanos = (long) (1e9 / fps);
            this.table = table;
            this.bySeq = bySeq;
        }

        @Override
        public Frame grab() throws FrameSourceException, InterruptedException {
            if (closed || seq >= jpeg.length) {
                throw new FrameSourceException(FrameSourceException.Kind.CLOSED, seq >= jpeg.length ? "all frames sent" : "closed");
            }
            long now = System.nanoTime();
            if (next < 0) next = now;
            long wait = next - now;
            if (wait > 0) TimeUnit.NANOSECONDS.sleep(wait);
            next += periodNanos;
            int i = (int) seq++;
            // the tags follow the script from here: a box that appears in this frame is readable from now on
            long synced = System.nanoTime();
            table.sync(truth[i].states());
            long t0 = System.nanoTime();
            try {
                var img = Jpeg.decode(jpeg[i]);
                long t1 = System.nanoTime();
                bySeq.put(seq, truth[i]);
                clocks.put(seq, new long[] {synced, System.nanoTime()});
                return new Frame(img, seq, Instant.now(), t1, (t1 - t0) / 1e6);
            } catch (IOException e) {
                throw new FrameSourceException(FrameSourceException.Kind.CORRUPT_FRAME, e.getMessage());
            }
        }

        @Override
        public String describe() {
            return "pre-rendered table script";
        }

        @Override
        public void close() {
            closed = true;
        }
    }

    /** The score against the truth (called on the station's event thread, in frame order). */
    private static final class Score {
        long frames, inView, inViewBound, correct, okPoses, swaps, wrong, results, ambiguous;
        /** Frames searched only around the expected markers (the rest whole: every 15th, arrivals, changes away from the markers). */
        long tracked;
        final Map<String, Integer> sinceArrival = new HashMap<>();
        /** Frames since the arrival that waited for the tag's ONS/PML lookup (the class's first tag only: lookups are cached per class). */
        final Map<String, Integer> lookupFrames = new HashMap<>();
        final List<Integer> latencyWithLookup = new ArrayList<>();
        final Map<String, Boolean> bound = new HashMap<>();
        final List<Integer> latency = new ArrayList<>();
        final Map<String, Integer> whyAmbiguous = new HashMap<>();
        final List<double[]> times = new ArrayList<>(); // latency, detect, track

        final Map<String, Integer> whyUnbound = new HashMap<>(), boundBy = new HashMap<>();
        /** Where the box-frames in view once bound that were not correct went (what, and whether just after a hand or near another box). */
        final Map<String, Integer> misses = new HashMap<>();
        /** Per box on the table not yet detected since it appeared: frames since its first frame in view; and the counts once detected. */
        final Map<String, Integer> undetected = new HashMap<>();
        final List<Integer> firstDetection = new ArrayList<>();
        /**
         * Per box on the table not yet detected: when its tag became readable (the sync of its first frame); and per arrival
         * the window from then to the stamp of the frame its marker was first detected in, plus the binder's read lag: a read
         * asked for inside it holds the tag but cannot vouch for the marker (docs/station.md), so its binding waits a poll.
         */
        final Map<String, Long> readableFrom = new HashMap<>();
        final List<Double> windowMs = new ArrayList<>();
        /**
         * Per arrival: the reply of the read that brought the tag and the stamp of the frame its marker was first seen in;
         * at its first pose, reply minus stamp (ms) — under the lag (or negative) the read was asked for before the sighting.
         */
        final Map<String, Instant> replyOf = new HashMap<>(), firstSeenStamp = new HashMap<>();
        final List<Double> replyAfterSightingMs = new ArrayList<>();
        final java.util.Set<String> onTable = new java.util.HashSet<>();
        /** Frames since each box was last under a hand (absent: never). */
        final Map<String, Integer> sinceHand = new HashMap<>();

        synchronized void binding(org.autoid.pose.station.TagBindingEvent b) {
            if (b.kind().equals("bound")) boundBy.merge(b.boundBy(), 1, Integer::sum);
            else whyUnbound.merge(b.reason().replaceAll("[0-9.]+", "#"), 1, Integer::sum);
        }

        /**
         * A departed tag is no longer bound: the box's frames in view before its next arrival are not "once bound"
         * (counted so, they were every re-arriving box's frames before the read that brings its tag back).
         */
        synchronized void departed(String epc) {
            bound.remove(epc);
            sinceArrival.remove(epc);
            lookupFrames.remove(epc);
        }

        synchronized void arrived(String epc, Instant reply) {
            replyOf.put(epc, reply);
            sinceArrival.put(epc, 0);
            lookupFrames.put(epc, 0);
            bound.remove(epc);
        }

        synchronized void frame(FrameEvent f, SimulatedTableCamera.Rendered t, long[] clock) {
            frames++;
            var tm = f.frame().timings();
            times.add(new double[] {tm.latencyMs(), tm.detectMs(), tm.trackMs()});
            if (tm.regionsOnly()) tracked++;
            Map<String, SimulatedTableCamera.BoxTruth> truthByEpc = new HashMap<>();
            for (SimulatedTableCamera.BoxTruth b : t.boxes()) truthByEpc.put(b.epcHex(), b);
            Map<String, TagResult> byEpc = new HashMap<>();
            for (TagResult r : f.results()) {
                byEpc.put(r.epcHex(), r);
                results++;
                if (r.status() == TagResult.Status.AMBIGUOUS) {
                    ambiguous++;
                    // the reason without its numbers, to see which rule leaves boxes unbound
                    String why = r.message().replaceAll("[0-9.]+", "#");
                    whyAmbiguous.merge(why.length() > 150 ? why.substring(0, 150) : why, 1, Integer::sum);
                }
                // frames waiting for the ONS/PML lookup are counted apart: no rule can bind a box of a class not known yet
                if (r.status() == TagResult.Status.LOOKUP_PENDING) lookupFrames.computeIfPresent(r.epcHex(), (k, v) -> v + 1);
                else sinceArrival.computeIfPresent(r.epcHex(), (k, v) -> v + 1);
                if (r.status() != TagResult.Status.OK) continue;
                okPoses++;
                if (!bound.containsKey(r.epcHex())) {
                    bound.put(r.epcHex(), true);
                    Integer s = sinceArrival.get(r.epcHex());
                    if (s != null) {
                        latency.add(s);
                        Instant rep = replyOf.get(r.epcHex()), seen = firstSeenStamp.get(r.epcHex());
                        replyAfterSightingMs.add(rep == null || seen == null ? Double.NaN : Duration.between(seen, rep).toNanos() / 1e6);
                        latencyWithLookup.add(s + lookupFrames.getOrDefault(r.epcHex(), 0));
                    }
                }
                Pose p = r.pose().estimate().pose();
                SimulatedTableCamera.BoxTruth mine = truthByEpc.get(r.epcHex());
                boolean right = mine != null && mine.present() && near(p, mine, 0.010);
                if (!right) {
                    wrong++;
                    for (SimulatedTableCamera.BoxTruth o : t.boxes())
                        if (o != mine && o.present() && near(p, o, 0.010)) { swaps++; break; }
                }
            }
            for (SimulatedTableCamera.BoxTruth b : t.boxes()) {
                // a box that just came onto the table: frames until a detected marker lies on its marker (4 px)
                if (!b.present()) {
                    onTable.remove(b.epcHex());
                    undetected.remove(b.epcHex());
                    readableFrom.remove(b.epcHex());
                    firstSeenStamp.remove(b.epcHex());
                    continue;
                }
                if (onTable.add(b.epcHex()) && b.truth().markerInFrame() && !b.occluded()) {
                    undetected.put(b.epcHex(), 0);
                    if (clock != null) readableFrom.put(b.epcHex(), clock[0]);
                }
                Integer u = undetected.get(b.epcHex());
                if (u != null && f.frame().detection() != null) {
                    boolean seen = false;
                    for (var m : f.frame().detection().markers())
                        if (Math.hypot(m.u() - b.truth().centre().u(), m.v() - b.truth().centre().v()) < 4) seen = true;
                    if (seen) {
                        firstDetection.add(u);
                        undetected.remove(b.epcHex());
                        firstSeenStamp.put(b.epcHex(), f.frame().time());
                        Long from = readableFrom.remove(b.epcHex());
                        if (from != null && clock != null)
                            windowMs.add((clock[1] - from) / 1e6 + org.autoid.pose.core.track.BinderConfig.STATION.readLagS() * 1000);
                    } else undetected.put(b.epcHex(), u + 1);
                }
            }
            for (SimulatedTableCamera.BoxTruth b : t.boxes()) {
                if (b.present() && b.occluded()) sinceHand.put(b.epcHex(), 0);
                else sinceHand.computeIfPresent(b.epcHex(), (k, v) -> v + 1);
            }
            for (SimulatedTableCamera.BoxTruth b : t.boxes()) {
                if (!b.present() || b.occluded() || !b.truth().markerInFrame()) continue;
                inView++;
                if (!bound.containsKey(b.epcHex())) continue;
                inViewBound++;
                TagResult r = byEpc.get(b.epcHex());
                String miss;
                if (r == null) miss = "tag not in the field";
                else if (r.status() == TagResult.Status.OK) {
                    Pose p = r.pose().estimate().pose(), q = b.truth().pose();
                    double dp = p.centre().minus(q.centre()).norm();
                    double dy = Math.abs(Pose.normalizeDeg(p.yawDeg() - q.yawDeg() + 180) - 180);
                    if (p.sideUp() == q.sideUp() && dp <= 0.002 && dy <= 1.0) {
                        correct++;
                        continue;
                    }
                    miss = p.sideUp() != q.sideUp() ? "ok, wrong side" : "ok, > 2 mm or > 1 deg";
                } else if (r.status() == TagResult.Status.AMBIGUOUS && r.trackId() >= 0) miss = "held (bound, re-acquired or inherited after the last read)";
                else if (r.status() == TagResult.Status.AMBIGUOUS) miss = "ambiguous, unbound";
                else if (r.status() == TagResult.Status.NO_MARKER && r.trackId() >= 0) miss = "no-marker, bound track not seen (marker not detected)";
                else miss = r.status().word;
                Integer h = sinceHand.get(b.epcHex());
                double near = Double.MAX_VALUE;
                for (SimulatedTableCamera.BoxTruth o : t.boxes())
                    if (o != b && o.present() && o.truth() != null) near = Math.min(near, o.truth().pose().centre().minus(b.truth().pose().centre()).norm());
                misses.merge(miss + (h != null && h <= 15 ? " | within 15 frames after a hand" : "") + (near < 0.1 ? " | another box within 0.1 m" : ""),
                        1, Integer::sum);
            }
        }

        private static boolean near(Pose p, SimulatedTableCamera.BoxTruth b, double m) {
            return b.truth() != null && p.centre().minus(b.truth().pose().centre()).norm() <= m;
        }

        synchronized void report(PrintWriter out, boolean json, FrameSize size, double fps, double secs, double renderS, int rendered,
                                 TableScript.Options opts, AntennaZones zones, Duration pollPeriod, int fullFrameEvery, Station.Stats stats) throws Exception {
            double[] lat = col(0), det = col(1), trk = col(2);
            double[] l = ErrorTable.stats(lat), d = ErrorTable.stats(det), k = ErrorTable.stats(trk);
            double[] bl = latency.stream().mapToDouble(Integer::doubleValue).toArray();
            double[] b = ErrorTable.stats(bl.length == 0 ? new double[] {Double.NaN} : bl);
            double maxBind = latency.stream().mapToInt(Integer::intValue).max().orElse(-1);
            double correctShare = inViewBound == 0 ? 0 : (double) correct / inViewBound;
            double ambShare = results == 0 ? 0 : (double) ambiguous / results;
            if (json) {
                ObjectNode o = new ObjectMapper().createObjectNode();
                o.put("width", size.width()); o.put("height", size.height()); o.put("fps_requested", fps); o.put("seconds", secs);
                o.put("boxes", opts.boxes()); o.put("same_class", opts.sameClass()); o.put("antennas", zones.isEmpty() ? 1 : zones.zones().size());
                o.put("frames", frames); o.put("processed_fps", frames / secs); o.put("dropped", stats.dropped());
                o.put("box_frames_in_view", inView); o.put("box_frames_in_view_bound", inViewBound); o.put("correct", correct);
                o.put("correct_share_once_bound", correctShare); o.put("ok_poses", okPoses); o.put("swaps", swaps); o.put("wrong_poses", wrong);
                o.put("ambiguous_share", ambShare); o.put("bind_frames_median", b[0]); o.put("bind_frames_max", maxBind); o.put("full_frame_every", fullFrameEvery);
                o.put("first_detection_frames_max", firstDetection.stream().mapToInt(Integer::intValue).max().orElse(-1));
                o.put("unvouched_window_ms_mean", windowMs.stream().mapToDouble(Double::doubleValue).average().orElse(Double.NaN));
                o.put("bind_frames_max_with_lookup", latencyWithLookup.stream().mapToInt(Integer::intValue).max().orElse(-1));
                o.put("track_ms_median", k[0]); o.put("track_ms_p95", k[1]); o.put("latency_median_ms", l[0]); o.put("latency_p95_ms", l[1]);
                o.put("tracked_fraction", frames == 0 ? 0 : (double) tracked / frames);
                o.put("detect_median_ms", d[0]); o.put("detect_p95_ms", d[1]); o.put("render_s", renderS); o.put("frames_rendered", rendered);
                ObjectNode m = o.putObject("not_correct_once_bound");
                misses.forEach(m::put);
                out.println(new ObjectMapper().writeValueAsString(o));
            } else {
                out.printf(Locale.ROOT, "table bench: %d boxes%s, %s polled every %d ms, whole frame searched every %d, %dx%d at %.0f fps, %.1f s played (%d frames rendered beforehand in %.1f s), %d processors%n",
                        opts.boxes(), opts.sameClass() ? " of the same class" : "", zones.isEmpty() ? "1 antenna" : zones.zones().size() + " antenna zones",
                        pollPeriod.toMillis(), fullFrameEvery, size.width(), size.height(), fps, secs, rendered, renderS, Runtime.getRuntime().availableProcessors());
                out.printf(Locale.ROOT, "frames      %d processed (%.1f/s), %d dropped%n", frames, frames / secs, stats.dropped());
                out.printf(Locale.ROOT, "box-frames  %d with the marker in view, %d of them bound, %d correct (right EPC, <= 2 mm, <= 1 deg): %.2f %% once bound%n",
                        inView, inViewBound, correct, 100 * correctShare);
                out.printf(Locale.ROOT, "identity    %d ok poses, %d swaps, %d wrong, ambiguous %.1f %% of results%n", okPoses, swaps, wrong, 100 * ambShare);
                out.printf(Locale.ROOT, "binding     frames from the arrival's read to the first pose: median %.0f, max %.0f (%d arrivals: %s)%n", b[0], maxBind, latency.size(),
                        latency);
                out.printf(Locale.ROOT, "            with the frames waiting for the class's ONS/PML lookup: %s%n", latencyWithLookup);
                out.printf(Locale.ROOT, "            frames from a box's first frame in view to its marker's first detection: %s%n", firstDetection);
                double sumW = windowMs.stream().mapToDouble(Double::doubleValue).sum();
                out.printf(Locale.ROOT, "            a read asked for from the box's appearance to its first sighting's stamp + %.0f ms cannot vouch for it: "
                                + "windows %s ms; at %d ms polls %.1f %% of arrivals are expected to wait a poll%n",
                        org.autoid.pose.core.track.BinderConfig.STATION.readLagS() * 1000, windowMs.stream().map(w -> String.format(Locale.ROOT, "%.1f", w)).toList(),
                        pollPeriod.toMillis(), windowMs.isEmpty() ? 0 : 100 * sumW / windowMs.size() / pollPeriod.toMillis());
                out.printf(Locale.ROOT, "            per arrival, the reply of the read that brought the tag after the stamp of its marker's first sighting: %s ms%n",
                        replyAfterSightingMs.stream().map(w -> String.format(Locale.ROOT, "%.1f", w)).toList());
                out.printf(Locale.ROOT, "%-22s %10s %10s%n", "", "median ms", "p95 ms");
                out.printf(Locale.ROOT, "%-22s %10.2f %10.2f%n", "latency capture->event", l[0], l[1]);
                out.printf(Locale.ROOT, "%-22s %10.2f %10.2f   (%.0f %% of frames tracked: regions only)%n", "  detect", d[0], d[1],
                        frames == 0 ? 0 : 100.0 * tracked / frames);
                out.printf(Locale.ROOT, "%-22s %10.3f %10.3f%n", "  tracker+binder", k[0], k[1]);
                out.printf(Locale.ROOT, "bindings    %s%n", boundBy);
                whyUnbound.entrySet().stream().sorted(Map.Entry.<String, Integer>comparingByValue().reversed()).limit(5)
                        .forEach(e -> out.printf(Locale.ROOT, "unbound     %6d x %s%n", e.getValue(), e.getKey()));
                whyAmbiguous.entrySet().stream().sorted(Map.Entry.<String, Integer>comparingByValue().reversed()).limit(5)
                        .forEach(e -> out.printf(Locale.ROOT, "ambiguous   %6d x %s%n", e.getValue(), e.getKey()));
                misses.entrySet().stream().sorted(Map.Entry.<String, Integer>comparingByValue().reversed())
                        .forEach(e -> out.printf(Locale.ROOT, "not correct %6d x %s%n", e.getValue(), e.getKey()));
            }
            out.flush();
        }

        private double[] col(int c) {
            double[] v = new double[times.size()];
            for (int i = 0; i < v.length; i++) v[i] = times.get(i)[c];
            return v.length == 0 ? new double[] {Double.NaN} : v;
        }
    }
}

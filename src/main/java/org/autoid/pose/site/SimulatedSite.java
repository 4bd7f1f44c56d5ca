package org.autoid.pose.site;

import com.fasterxml.jackson.databind.node.ObjectNode;
import org.autoid.pose.core.autoid.Epc;
import org.autoid.pose.core.site.SiteLayout;
import org.autoid.pose.core.site.SiteTransform;

import java.time.Instant;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Locale;
import java.util.Random;
import java.util.Set;
import java.util.concurrent.Executors;
import java.util.concurrent.ScheduledExecutorService;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicLong;

/**
 * {@code pose site --sim} and {@code --bench}: N stations of a {@link SiteLayout} as event
 * generators, each with its own MQTT client ({@link StationLink}). No rendering and no marker
 * detection: at every frame tick each station reports what its reader field holds — an {@code ok}
 * pose (the box's true pose in its table frame plus 0.5 mm / 0.2° of noise) per box in the field,
 * or one {@code no-tag} line — with the station's JSON line keys, and arrivals/departures on
 * {@code tags}. What the live station does per frame is measured in docs/performance.md; this
 * measures the site.
 */
public final class SimulatedSite implements AutoCloseable {
    /** Station field spacing on the grid: fields of 0.09 m radius overlap by 0.03 m. */
    public static final double SPACING = 0.15, FIELD_X = 0.048, FIELD_Y = 0, FIELD_R = 0.09;

    private final SiteLayout layout;
    private final List<StationLink> links;
    private final int boxes;
    private final double speed;
    private final double fps;
    private final List<Set<Integer>> inField = new ArrayList<>();
    private final List<Random> noise = new ArrayList<>();
    private final String[] epcUri, epcHex;
    private final AtomicLong events = new AtomicLong(), tagMessages = new AtomicLong();
    private final ScheduledExecutorService clock = Executors.newSingleThreadScheduledExecutor(r -> {
        Thread t = new Thread(r, "site-sim-clock");
        t.setDaemon(true);
        return t;
    });
    private long t0;
    private long frame;

    /**
     * @param links  one per station of {@code layout}, in order (their site poses are the layout's)
     * @param boxes  boxes on the conveyor
     * @param speed  conveyor speed, m/s
     */
    public SimulatedSite(SiteLayout layout, List<StationLink> links, int boxes, double speed, double fps) {
        if (links.size() != layout.stations().size()) throw new IllegalArgumentException("one link per station");
        if (fps <= 0) throw new IllegalArgumentException("--fps must be > 0");
        this.layout = layout;
        this.links = links;
        this.boxes = boxes;
        this.speed = speed;
        this.fps = fps;
        epcUri = new String[boxes];
        epcHex = new String[boxes];
        for (int k = 0; k < boxes; k++) {
            epcUri[k] = "urn:epc:id:gid:95100000.12345." + (k + 1);
            epcHex[k] = Epc.parse(epcUri[k]).toHex();
        }
        for (int i = 0; i < links.size(); i++) {
            inField.add(new HashSet<>());
            noise.add(new Random(i + 1));
        }
    }

    public static SiteLayout layout(int stations) {
        return SiteLayout.grid(stations, SPACING, FIELD_X, FIELD_Y, FIELD_R);
    }

    public SiteLayout layout() {
        return layout;
    }

    public List<StationLink> links() {
        return links;
    }

    public void start() {
        links.forEach(StationLink::start);
        startClock();
    }

    /** Connects every station first (up to {@code timeout}), then starts the clock: what is measured is the site running, not 50 clients connecting. */
    public void startConnected(java.time.Duration timeout) throws InterruptedException, java.io.IOException {
        links.forEach(StationLink::start);
        for (StationLink l : links) {
            if (!l.link().awaitConnected(timeout)) throw new java.io.IOException("station " + l.config().station() + " could not connect to " + l.config().url());
        }
        startClock();
    }

    private void startClock() {
        t0 = System.nanoTime();
        clock.scheduleAtFixedRate(this::tick, 0, Math.max(1, Math.round(1e6 / fps)), TimeUnit.MICROSECONDS);
    }

    /** The true site pose of box k at time t (seconds since start): x, y, yaw. */
    public double[] truth(int k, double t) {
        SiteLayout.RoutePoint p = layout.at(speed * t + k * layout.routeLength() / boxes);
        return new double[] {p.x(), p.y(), p.headingDeg() + 15 * k};
    }

    private void tick() {
        double t = (System.nanoTime() - t0) / 1e9;
        Instant now = Instant.now();
        long f = frame++;
        double[][] truth = new double[boxes][];
        for (int k = 0; k < boxes; k++) truth[k] = truth(k, t);
        for (int i = 0; i < links.size(); i++) {
            SiteLayout.StationSpot spot = layout.stations().get(i);
            StationLink link = links.get(i);
            Set<Integer> now_in = new HashSet<>();
            for (int k = 0; k < boxes; k++) if (spot.inField(truth[k][0], truth[k][1])) now_in.add(k);
            Set<Integer> was = inField.get(i);
            for (int k : now_in) if (!was.contains(k)) { link.publishTag("arrival", epcHex[k], 1, now); tagMessages.incrementAndGet(); }
            for (int k : was) if (!now_in.contains(k)) { link.publishTag("departure", epcHex[k], 1, now); tagMessages.incrementAndGet(); }
            inField.set(i, now_in);
            if (now_in.isEmpty()) {
                link.publishEvent(line(spot, null, 0, f, now, 0, null));
                events.incrementAndGet();
            }
            for (int k : now_in) {
                link.publishEvent(line(spot, truth[k], k, f, now, now_in.size(), noise.get(i)));
                events.incrementAndGet();
            }
        }
    }

    /** A frame outcome with the station's JSON line keys (StationJson). */
    private ObjectNode line(SiteLayout.StationSpot spot, double[] siteTruth, int k, long frameSeq, Instant time, int tags, Random rnd) {
        ObjectNode o = SiteMessages.MAPPER.createObjectNode();
        o.put("image", spot.id() + "#" + frameSeq);
        if (siteTruth == null) {
            o.put("status", "no-tag");
            o.put("message", "no tag in the reader's field");
            for (String key : List.of("epc", "side_up", "side_down", "x_m", "y_m", "z_m", "yaw_deg", "qw", "qx", "qy", "qz", "u_px", "v_px",
                    "angle_img_deg", "quality")) o.putNull(key);
        } else {
            SiteTransform tf = spot.pose();
            double[] tab = tf.toTable(siteTruth[0], siteTruth[1]);
            double yaw = org.autoid.pose.core.site.Angles.normalize(siteTruth[2] - tf.yawDeg() + rnd.nextGaussian() * 0.2);
            int side = k % 2 == 0 ? 1 : 3;
            o.put("status", "ok");
            o.putNull("message");
            o.put("epc", epcUri[k]);
            o.put("side_up", side);
            o.put("side_down", side + 1);
            o.put("x_m", tab[0] + rnd.nextGaussian() * 0.0005);
            o.put("y_m", tab[1] + rnd.nextGaussian() * 0.0005);
            o.put("z_m", 0.025);
            o.put("yaw_deg", yaw);
            for (String key : List.of("qw", "qx", "qy", "qz", "u_px", "v_px", "angle_img_deg")) o.putNull(key);
            o.put("quality", 0.85 + 0.1 * rnd.nextDouble());
        }
        o.put("frame_seq", frameSeq);
        o.put("time", time.toString());
        o.put("t_capture_ms", 0.0);
        o.put("t_wait_ms", 0.0);
        o.put("t_detect_ms", 0.0);
        o.put("t_pose_ms", 0.0);
        o.put("latency_ms", 0.0);
        o.put("dropped", 0);
        o.put("tags", tags);
        return o;
    }

    public long events() {
        return events.get();
    }

    public long tagMessages() {
        return tagMessages.get();
    }

    /** Stops the clock (no more events); the links stay open. */
    public void stopClock() {
        clock.shutdown();
        try {
            clock.awaitTermination(5, TimeUnit.SECONDS);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }

    @Override
    public void close() {
        stopClock();
        for (StationLink l : links) l.close(java.time.Duration.ofSeconds(30));
    }

    @Override
    public String toString() {
        return String.format(Locale.ROOT, "%d stations, %d boxes at %.2f m/s, %.0f frames/s", links.size(), boxes, speed, fps);
    }
}

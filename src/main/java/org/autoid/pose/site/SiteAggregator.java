package org.autoid.pose.site;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import org.autoid.pose.adapter.mqtt.MqttCredentials;
import org.autoid.pose.adapter.mqtt.MqttLink;
import org.autoid.pose.adapter.mqtt.MqttUrl;
import org.autoid.pose.adapter.mqtt.SiteTopics;
import org.autoid.pose.core.site.Conflict;
import org.autoid.pose.core.site.ObjectTracker;
import org.autoid.pose.core.site.Observation;
import org.autoid.pose.core.site.SeqDedup;
import org.autoid.pose.core.site.SitePose;

import java.time.Duration;
import java.time.Instant;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.Executor;
import java.util.concurrent.atomic.AtomicLong;
import java.util.function.Consumer;

/**
 * {@code pose site}: one live picture of every box on the site. Subscribes to all the site's
 * stations with a persistent session (what the stations publish while it is down waits in the
 * broker, within the broker's queue), drops QoS 1 redeliveries by (station, seq), fuses
 * overlapping stations' poses ({@link ObjectTracker}), publishes each object's last site pose
 * retained on {@code pose/v1/{site}/objects/{epc}}, and tells its {@link SiteListener}s. Messages
 * are handled one at a time on the client's thread and acknowledged after they are handled.
 * Garbage on any topic is counted and logged once per topic; it never stops the aggregator.
 */
public final class SiteAggregator implements AutoCloseable {
    public record Config(MqttUrl url, MqttCredentials credentials, MqttLink.Version version, String site, String clientId,
                         long fusionWindowMs, boolean publishObjects, Executor nettyExecutor, int nettyThreads) {
        public Config {
            SiteTopics.checkName(site, "--site");
            version = version == null ? MqttLink.Version.V5 : version;
            clientId = clientId == null ? "pose-site-" + site : clientId;
        }

        public static Config of(MqttUrl url, String site) {
            return new Config(url, null, MqttLink.Version.V5, site, null, 100, true, null, 0);
        }

        public Config withCredentials(MqttCredentials c) {
            return new Config(url, c, version, site, clientId, fusionWindowMs, publishObjects, nettyExecutor, nettyThreads);
        }

        public Config withVersion(MqttLink.Version v) {
            return new Config(url, credentials, v, site, clientId, fusionWindowMs, publishObjects, nettyExecutor, nettyThreads);
        }

        public Config withNetty(Executor e, int threads) {
            return new Config(url, credentials, version, site, clientId, fusionWindowMs, publishObjects, e, threads);
        }

        public Config withPublishObjects(boolean b) {
            return new Config(url, credentials, version, site, clientId, fusionWindowMs, b, nettyExecutor, nettyThreads);
        }
    }

    /** A station as last heard of; {@code pose} its site pose when its status says (else null). */
    public record StationState(String station, String state, Instant time, long overflowed,
                               org.autoid.pose.core.site.SiteTransform pose) {
        public boolean online() {
            return state.equals("online");
        }
    }

    public record Stats(long received, long events, long tags, long duplicates, long garbage, long objectUpdates, long conflicts,
                        long notOk) {}

    private final Config cfg;
    private final SiteTopics topics;
    private final MqttLink link;
    private final List<SiteListener> listeners = new CopyOnWriteArrayList<>();
    private final Consumer<String> log;
    private final SeqDedup dedup = new SeqDedup();
    private final ObjectTracker tracker;
    private final Map<String, StationState> stations = new ConcurrentHashMap<>();
    private final Set<String> garbageTopics = new HashSet<>();
    private final Map<String, SitePose> dirty = new java.util.LinkedHashMap<>();
    private final java.util.concurrent.ScheduledExecutorService objectsClock;
    private final AtomicLong received = new AtomicLong(), events = new AtomicLong(), tags = new AtomicLong(),
            garbage = new AtomicLong(), updates = new AtomicLong(), conflicts = new AtomicLong(), notOk = new AtomicLong();

    public SiteAggregator(Config cfg, Consumer<String> log) {
        this.cfg = cfg;
        this.log = log;
        this.topics = new SiteTopics(cfg.site());
        this.tracker = new ObjectTracker(cfg.fusionWindowMs());
        MqttLink.Options o = MqttLink.Options.of(cfg.url(), cfg.clientId()).withCredentials(cfg.credentials())
                .withSessionExpiry(Duration.ofDays(1)).withVersion(cfg.version());
        if (cfg.nettyExecutor() != null) o = o.withNetty(cfg.nettyExecutor(), cfg.nettyThreads());
        link = new MqttLink(o, this::handle);
        objectsClock = java.util.concurrent.Executors.newSingleThreadScheduledExecutor(r -> {
            Thread th = new Thread(r, "mqtt-in-objects-" + cfg.site());
            th.setDaemon(true);
            return th;
        });
        if (cfg.publishObjects()) objectsClock.scheduleWithFixedDelay(this::publishObjects, OBJECTS_PERIOD_MS, OBJECTS_PERIOD_MS,
                java.util.concurrent.TimeUnit.MILLISECONDS);
        link.subscribe(topics.allStations());
        link.onConnected(() -> log.accept("subscribed to " + topics.allStations() + " on " + cfg.url()));
        link.onDisconnected(ex -> log.accept("broker " + cfg.url() + " unreachable (" + StationLink.reason(ex) + "); reconnecting"));
    }

    public void addListener(SiteListener l) {
        listeners.add(l);
    }

    public void start() {
        link.start();
    }

    public MqttLink link() {
        return link;
    }

    public SiteTopics topics() {
        return topics;
    }

    private synchronized void handle(MqttLink.Message m) {
        received.incrementAndGet();
        var t = topics.parse(m.topic());
        if (t.isEmpty()) {
            garbage(m.topic(), "not a station topic of site " + cfg.site());
            return;
        }
        String station = t.get().station();
        try {
            ObjectNode n = SiteMessages.parse(m.payload());
            switch (t.get().kind()) {
                case STATUS -> status(station, n);
                case EVENTS -> event(station, n);
                case TAGS -> tag(station, n);
            }
        } catch (SiteMessages.Garbage g) {
            garbage(m.topic(), g.getMessage());
        } catch (RuntimeException e) {
            garbage(m.topic(), "unreadable: " + e); // a bug must not stop the site
        }
    }

    private void status(String station, ObjectNode n) throws SiteMessages.Garbage {
        SiteMessages.checkStation(n, station);
        JsonNode st = n.get("state");
        if (st == null || !st.isTextual() || !(st.asText().equals("online") || st.asText().equals("offline"))) {
            throw new SiteMessages.Garbage("'state' is not online or offline");
        }
        Instant time = SiteMessages.time(n);
        long over = n.path("overflowed").asLong(0);
        stations.put(station, new StationState(station, st.asText(), time, over, SiteMessages.statusPose(n)));
        for (SiteListener l : listeners) l.stationState(station, st.asText(), time, over);
    }

    private void event(String station, ObjectNode n) throws SiteMessages.Garbage {
        SiteMessages.checkStation(n, station);
        long seq = SiteMessages.seq(n);
        Instant time = SiteMessages.time(n);
        JsonNode status = n.get("status");
        if (status == null || !status.isTextual()) throw new SiteMessages.Garbage("no 'status'");
        Observation obs = status.asText().equals("ok") ? SiteMessages.observation(n, station, time) : null;
        if (!dedup.firstTime(station, seq)) return;
        events.incrementAndGet();
        for (SiteListener l : listeners) l.accepted(station, seq, time, false);
        if (obs == null) {
            notOk.incrementAndGet();
            return;
        }
        ObjectTracker.Update u = tracker.add(obs);
        if (u == null) return;
        for (Conflict c : u.conflicts()) {
            conflicts.incrementAndGet();
            for (SiteListener l : listeners) l.conflict(c);
        }
        updates.incrementAndGet();
        SitePose p = u.pose();
        if (cfg.publishObjects()) dirty.put(p.epc(), p);
        for (SiteListener l : listeners) l.objectUpdated(p);
    }

    private void tag(String station, ObjectNode n) throws SiteMessages.Garbage {
        SiteMessages.checkStation(n, station);
        long seq = SiteMessages.seq(n);
        Instant time = SiteMessages.time(n);
        JsonNode ev = n.get("event"), epc = n.get("epc");
        if (ev == null || !(ev.asText().equals("arrival") || ev.asText().equals("departure"))) {
            throw new SiteMessages.Garbage("'event' is not arrival or departure");
        }
        if (epc == null || !epc.isTextual()) throw new SiteMessages.Garbage("no 'epc'");
        if (!dedup.firstTime(station, seq)) return;
        tags.incrementAndGet();
        for (SiteListener l : listeners) l.accepted(station, seq, time, true);
    }

    private void garbage(String topic, String reason) {
        garbage.incrementAndGet();
        boolean first = garbageTopics.size() < 10_000 && garbageTopics.add(topic);
        if (first) log.accept("garbage on " + topic + ": " + reason + " (counted; further garbage on this topic is not logged)");
        for (SiteListener l : listeners) l.garbage(topic, reason, first);
    }

    /**
     * The retained {@code objects/{epc}} topics get each object's last pose at most every
     * {@link #OBJECTS_PERIOD_MS} (the listeners and stdout get every update): two fused 30 frames/s
     * stations update an object 60 times a second, and the retained topic is for whoever joins
     * late, not a stream (that is {@code events}).
     */
    public static final long OBJECTS_PERIOD_MS = 100;

    private void publishObjects() {
        List<SitePose> out;
        synchronized (this) {
            if (dirty.isEmpty()) return;
            out = List.copyOf(dirty.values());
            dirty.clear();
        }
        for (SitePose p : out) link.publish(topics.object(p.epc()), SiteMessages.bytes(SiteMessages.object(p)), 1, true);
    }

    public synchronized Stats stats() {
        return new Stats(received.get(), events.get(), tags.get(), dedup.duplicates(), garbage.get(), updates.get(), conflicts.get(),
                notOk.get());
    }

    public synchronized Map<String, SitePose> objects() {
        return tracker.all();
    }

    public Map<String, StationState> stations() {
        return Map.copyOf(stations);
    }

    @Override
    public void close() {
        objectsClock.shutdown();
        publishObjects(); // the last poses are not held back
        link.close();
    }
}

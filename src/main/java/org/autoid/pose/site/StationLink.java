package org.autoid.pose.site;

import org.autoid.pose.adapter.mqtt.MqttCredentials;
import org.autoid.pose.adapter.mqtt.MqttLink;
import org.autoid.pose.adapter.mqtt.MqttUrl;
import org.autoid.pose.adapter.mqtt.Outbox;
import org.autoid.pose.adapter.mqtt.SeqFile;
import org.autoid.pose.adapter.mqtt.SiteTopics;
import org.autoid.pose.core.site.SiteTransform;

import com.fasterxml.jackson.databind.node.ObjectNode;

import java.time.Duration;
import java.time.Instant;
import java.util.Locale;
import java.util.concurrent.Executor;
import java.util.function.Consumer;

/**
 * One station's connection to the site: its MQTT client with the retained {@code offline} Last
 * Will, the retained {@code online} status at every connection, the bounded outbox, and the
 * station's sequence numbers. {@link StationPublisher} feeds it the live station's events; the
 * simulation and the bench feed it generated ones.
 */
public final class StationLink implements AutoCloseable {
    /** Default queue: 8192 messages, 4.5 min of one box at 30 frames/s (issue 14 asks at least 60 s). */
    public static final int DEFAULT_QUEUE = 8192;

    /** What a station needs to reach its site. */
    public record Config(MqttUrl url, MqttCredentials credentials, MqttLink.Version version, String site, String station,
                         SiteTransform sitePose, int queueSize, SeqFile seq, Duration replayWindow, Executor nettyExecutor,
                         int nettyThreads) {
        public Config {
            SiteTopics.checkName(site, "--site");
            SiteTopics.checkName(station, "--station-id");
            if (queueSize < 1) throw new IllegalArgumentException("--mqtt-queue must be >= 1");
            sitePose = sitePose == null ? SiteTransform.IDENTITY : sitePose;
            version = version == null ? MqttLink.Version.V5 : version;
            replayWindow = replayWindow == null ? Duration.ofSeconds(10) : replayWindow;
        }

        public static Config of(MqttUrl url, String site, String station, SeqFile seq) {
            return new Config(url, null, MqttLink.Version.V5, site, station, SiteTransform.IDENTITY, DEFAULT_QUEUE, seq, null, null, 0);
        }
    }

    private final Config cfg;
    private final SiteTopics topics;
    private final MqttLink link;
    private final Outbox outbox;
    private final Consumer<String> log;
    private final java.util.concurrent.atomic.AtomicLong firstSeq = new java.util.concurrent.atomic.AtomicLong(-1),
            lastSeq = new java.util.concurrent.atomic.AtomicLong(-1), published = new java.util.concurrent.atomic.AtomicLong();
    private long reportedOverflow;
    private boolean closed;
    private long lastOverflowReport;

    /** @param log one line per notable thing (connection lost/back, queue overflow); never credentials */
    public StationLink(Config cfg, Consumer<String> log) {
        this.cfg = cfg;
        this.topics = new SiteTopics(cfg.site());
        this.log = log;
        byte[] will = SiteMessages.bytes(SiteMessages.status(cfg.station(), "offline", Instant.now(), 0, cfg.sitePose()));
        MqttLink.Options o = MqttLink.Options.of(cfg.url(), "pose-station-" + cfg.site() + "-" + cfg.station())
                .withCredentials(cfg.credentials()).withWill(new MqttLink.Will(topics.status(cfg.station()), will))
                .withSessionExpiry(Duration.ofMinutes(10)).withVersion(cfg.version());
        if (cfg.nettyExecutor() != null) o = o.withNetty(cfg.nettyExecutor(), cfg.nettyThreads());
        link = new MqttLink(o, null);
        outbox = new Outbox(link, cfg.queueSize(), 256, cfg.replayWindow(), cfg.station());
        link.onConnected(() -> {
            log.accept("connected to " + cfg.url() + " as station " + cfg.station() + " of site " + cfg.site());
            publishStatus("online");
        });
        link.onDisconnected(ex -> log.accept("broker " + cfg.url() + " unreachable (" + reason(ex) + "); queueing"));
    }

    static String reason(Throwable ex) {
        if (ex == null) return "closed";
        String m = ex.getMessage();
        return ex.getClass().getSimpleName() + (m == null ? "" : ": " + m);
    }

    public void start() {
        link.start();
    }

    public Config config() {
        return cfg;
    }

    public SiteTopics topics() {
        return topics;
    }

    public MqttLink link() {
        return link;
    }

    public Outbox.Stats stats() {
        return outbox.stats();
    }

    /** Sends a frame outcome (the station's JSON line) on {@code events}; returns its seq. */
    public long publishEvent(ObjectNode line) {
        long seq = nextSeq();
        offer(topics.events(cfg.station()), SiteMessages.event(line, cfg.station(), seq, cfg.sitePose()));
        return seq;
    }

    /** Sends an arrival/departure on {@code tags}; returns its seq. */
    public long publishTag(String event, String epcHex, int antenna, Instant time) {
        long seq = nextSeq();
        offer(topics.tags(cfg.station()), SiteMessages.tag(event, epcHex, antenna, time, cfg.station(), seq));
        return seq;
    }

    private long nextSeq() {
        long seq = cfg.seq().next();
        firstSeq.compareAndSet(-1, seq);
        lastSeq.set(seq);
        published.incrementAndGet();
        return seq;
    }

    /** Messages given to {@link #publishEvent}/{@link #publishTag} so far, and their first and last seq (-1 before any). */
    public long published() {
        return published.get();
    }

    public long firstSeq() {
        return firstSeq.get();
    }

    public long lastSeq() {
        return lastSeq.get();
    }

    private void offer(String topic, ObjectNode msg) {
        if (!outbox.offer(topic, SiteMessages.bytes(msg))) {
            long now = System.nanoTime();
            long n = outbox.overflowed();
            synchronized (this) {
                if (reportedOverflow == 0 || now - lastOverflowReport > 10_000_000_000L) {
                    log.accept(String.format(Locale.ROOT, "queue full (%d messages): %d oldest messages dropped so far (broker unreachable)",
                            cfg.queueSize(), n));
                    reportedOverflow = n;
                    lastOverflowReport = now;
                }
            }
        }
    }

    private void publishStatus(String state) {
        link.publish(topics.status(cfg.station()), SiteMessages.bytes(SiteMessages.status(cfg.station(), state, Instant.now(),
                outbox.overflowed(), cfg.sitePose())), 1, true);
    }

    /** Delivers what is queued (up to {@code timeout}), publishes {@code offline}, disconnects cleanly. */
    public synchronized void close(Duration timeout) {
        if (closed) return;
        closed = true;
        try {
            if (link.isConnected() && !outbox.drain(timeout)) {
                log.accept(outbox.stats().waiting() + " messages not delivered before closing");
            }
            if (link.isConnected()) {
                link.publish(topics.status(cfg.station()), SiteMessages.bytes(SiteMessages.status(cfg.station(), "offline",
                        Instant.now(), outbox.overflowed(), cfg.sitePose())), 1, true).get(2, java.util.concurrent.TimeUnit.SECONDS);
            }
        } catch (Exception e) {
            if (e instanceof InterruptedException) Thread.currentThread().interrupt();
        }
        outbox.close();
        link.close();
        long lost = outbox.overflowed();
        if (lost > 0) log.accept(lost + " messages dropped in all (queue overflow)");
    }

    @Override
    public void close() {
        close(Duration.ofSeconds(5));
    }
}

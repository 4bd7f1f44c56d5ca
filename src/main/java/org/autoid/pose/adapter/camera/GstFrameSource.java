package org.autoid.pose.adapter.camera;

import org.autoid.pose.core.vision.image.RgbU8;
import org.freedesktop.gstreamer.Bin;
import org.freedesktop.gstreamer.Buffer;
import org.freedesktop.gstreamer.Bus;
import org.freedesktop.gstreamer.Element;
import org.freedesktop.gstreamer.FlowReturn;
import org.freedesktop.gstreamer.Gst;
import org.freedesktop.gstreamer.Pipeline;
import org.freedesktop.gstreamer.Sample;
import org.freedesktop.gstreamer.StateChangeReturn;
import org.freedesktop.gstreamer.Structure;
import org.freedesktop.gstreamer.elements.AppSink;
import org.freedesktop.gstreamer.query.LatencyQuery;
import org.freedesktop.gstreamer.glib.GError;

import java.net.URI;
import java.nio.ByteBuffer;
import java.time.Duration;
import java.time.Instant;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

/**
 * Frames from a GStreamer pipeline ending in the station's {@code appsink} (named {@value #SINK}), which
 * asks for {@code video/x-raw,format=RGB} and keeps only the newest frame (max-buffers=1, drop, no clock
 * sync: the station's own "latest frame wins" starts at the sink). Two uses:
 * <ul>
 * <li>{@link #rtsp}: an IP camera's RTSP stream — H.264, H.265 or MJPEG, whatever its SDP says;
 *     {@code rtspsrc} → {@code decodebin} (depayloader, parser, libav decoder) → {@code videoconvert};
 *     transport TCP (interleaved in the RTSP connection: passes NAT and firewalls, no loss) or UDP (lower
 *     latency on a clean LAN), credentials set on {@code rtspsrc} (Basic or Digest, as the camera asks),
 *     never put into the pipeline text.</li>
 * <li>{@link #pipeline}: any pipeline text, e.g. {@code v4l2src device=/dev/video0 ! image/jpeg,width=1280,height=720,framerate=30/1 ! jpegdec};
 *     when it has no element named {@value #SINK}, {@code ! videoconvert ! appsink name=pose} is appended.</li>
 * </ul>
 * Each frame's buffer is copied into a fresh {@link RgbU8} in one bulk copy (GStreamer's RGB rows are
 * 4-byte aligned: the row stride is kept, not repacked). Its {@code captureNanos} is the frame's arrival:
 * for a pipeline with a live source (a camera) the buffer's capture timestamp on the pipeline clock, mapped
 * onto {@link System#nanoTime()}; for RTSP and other pipelines the moment the decoded frame reached the sink. A lost stream (error, end of stream, no
 * frame for {@code frameTimeout}) is {@link FrameSourceException.Kind#LOST}; the next grab rebuilds the
 * pipeline after a back-off doubling from {@code backoffInitial} to {@code backoffMax}. A refused password,
 * a missing element or plugin is {@link FrameSourceException.Kind#UNAVAILABLE}: one line, no retries.
 */
public final class GstFrameSource implements FrameSource {
    public static final String SINK = "pose";
    public static final Duration DEFAULT_FIRST_FRAME_TIMEOUT = Duration.ofSeconds(10), DEFAULT_FRAME_TIMEOUT = Duration.ofSeconds(5);

    public enum Transport {
        TCP("tcp"), UDP("udp"), AUTO("udp-mcast+udp+tcp");

        final String protocols;

        Transport(String protocols) {
            this.protocols = protocols;
        }
    }

    private final String description;
    private final String launch;
    private final URI rtspLocation;
    private final CameraCredentials credentials;
    private final Transport transport;
    private final int latencyMs;
    private final Duration firstFrameTimeout, frameTimeout, backoffInitial, backoffMax;
    private final List<String> required;

    private final Object lock = new Object();
    private Pipeline pipeline;            // guarded by lock
    private Handoff latest;               // guarded by lock: newest frame not yet grabbed
    private FrameSourceException failure; // guarded by lock: what the bus said went wrong
    private long generation;              // guarded by lock: bumps at each (re)build, so a dying pipeline's callbacks are ignored
    private boolean gotFrame;
    private long liveBase = Long.MIN_VALUE; // guarded by lock: base time + (System.nanoTime() - pipeline clock) of a live pipeline; MIN_VALUE = not (yet) known live
    private boolean liveChecked;
    private long seq;
    private Duration backoff = Duration.ZERO;
    private long retryAtNanos;
    private volatile boolean closed;

    private record Handoff(RgbU8 image, long arrivalNanos, long copiedNanos, double copyMs) {}

    private GstFrameSource(String description, String launch, URI rtspLocation, CameraCredentials credentials, Transport transport,
                           int latencyMs, Duration firstFrameTimeout, Duration frameTimeout, Duration backoffInitial, Duration backoffMax,
                           List<String> required) {
        this.description = description;
        this.launch = launch;
        this.rtspLocation = rtspLocation;
        this.credentials = credentials;
        this.transport = transport;
        this.latencyMs = latencyMs;
        this.firstFrameTimeout = firstFrameTimeout;
        this.frameTimeout = frameTimeout;
        this.backoffInitial = backoffInitial;
        this.backoffMax = backoffMax;
        this.required = required;
    }

    /** An RTSP camera with the default timeouts and back-off (200 ms doubling to 5 s) and a 100 ms jitter buffer. */
    public static GstFrameSource rtsp(URI uri, CameraCredentials credentials, Transport transport) {
        return rtsp(uri, credentials, transport, 100, DEFAULT_FIRST_FRAME_TIMEOUT, DEFAULT_FRAME_TIMEOUT, Duration.ofMillis(200), Duration.ofSeconds(5));
    }

    /** @param latencyMs rtspsrc's jitter buffer (its own default is 2000 ms; a camera on a LAN needs far less) */
    public static GstFrameSource rtsp(URI uri, CameraCredentials credentials, Transport transport, int latencyMs,
                                      Duration firstFrameTimeout, Duration frameTimeout, Duration backoffInitial, Duration backoffMax) {
        String s = uri.getScheme() == null ? "" : uri.getScheme().toLowerCase(Locale.ROOT);
        if (!s.equals("rtsp") && !s.equals("rtsps")) throw new IllegalArgumentException("not an rtsp:// URL: " + CameraCredentials.withoutUserInfo(uri));
        URI location = CameraCredentials.withoutUserInfo(uri);
        String launch = "rtspsrc name=src ! decodebin ! videoconvert ! appsink name=" + SINK;
        return new GstFrameSource("rtsp " + location + " (" + transport.name().toLowerCase(Locale.ROOT) + ")", launch, location, credentials,
                transport, latencyMs, firstFrameTimeout, frameTimeout, backoffInitial, backoffMax,
                List.of("rtspsrc", "decodebin", "videoconvert", "appsink"));
    }

    /** Any pipeline (gst-launch syntax); the station's sink is appended unless the text names it. */
    public static GstFrameSource pipeline(String description) {
        return pipeline(description, DEFAULT_FIRST_FRAME_TIMEOUT, DEFAULT_FRAME_TIMEOUT, Duration.ofMillis(200), Duration.ofSeconds(5));
    }

    public static GstFrameSource pipeline(String description, Duration firstFrameTimeout, Duration frameTimeout, Duration backoffInitial,
                                          Duration backoffMax) {
        String d = description.strip();
        if (d.isEmpty()) throw new IllegalArgumentException("empty camera pipeline");
        String launch = namesSink(d) ? d : d + " ! videoconvert ! appsink name=" + SINK;
        return new GstFrameSource("gstreamer " + d, launch, null, null, Transport.AUTO, 0, firstFrameTimeout, frameTimeout,
                backoffInitial, backoffMax, List.of("videoconvert", "appsink"));
    }

    static boolean namesSink(String launch) {
        return launch.matches("(?s).*\\bname\\s*=\\s*\"?" + SINK + "\"?(\\s.*|$)");
    }

    /** The pipeline text actually launched (without credentials, which are set as properties). */
    public String launchLine() {
        return launch;
    }

    @Override
    public String describe() {
        return description;
    }

    @Override
    public Frame grab() throws FrameSourceException, InterruptedException {
        if (closed) throw closedException();
        boolean fresh = false;
        synchronized (lock) {
            if (pipeline == null) fresh = true;
        }
        if (fresh) start();
        long deadline = System.nanoTime() + (gotFrame ? frameTimeout : firstFrameTimeout).toNanos();
        Handoff h;
        synchronized (lock) {
            while (latest == null && failure == null && !closed) {
                long left = deadline - System.nanoTime();
                if (left <= 0) break;
                lock.wait(Math.max(1, Math.min(left / 1_000_000, 100)));
            }
            h = latest;
            latest = null;
        }
        if (closed) throw closedException();
        if (h == null) {
            FrameSourceException f;
            synchronized (lock) {
                f = failure;
            }
            if (f == null) f = new FrameSourceException(FrameSourceException.Kind.LOST, description + ": no frame for "
                    + (gotFrame ? frameTimeout : firstFrameTimeout).toMillis() + " ms; reconnecting");
            lose();
            throw f;
        }
        if (!liveChecked) checkLive();
        gotFrame = true;
        backoff = Duration.ZERO;
        long arrival = h.arrivalNanos;
        return new Frame(h.image, ++seq, Instant.now(), arrival, h.copyMs);
    }

    private FrameSourceException closedException() {
        return new FrameSourceException(FrameSourceException.Kind.CLOSED, description + " is closed");
    }

    /** Builds and plays the pipeline (after the back-off when the last one failed). */
    private void start() throws FrameSourceException, InterruptedException {
        long wait = retryAtNanos - System.nanoTime();
        while (wait > 0) {
            if (closed) throw closedException();
            Thread.sleep(Math.min(50, wait / 1_000_000 + 1));
            wait = retryAtNanos - System.nanoTime();
        }
        GstRuntime.require(required, description);
        List<GError> errors = new ArrayList<>();
        Element parsed;
        try {
            parsed = Gst.parseLaunch(launch, errors);
        } catch (RuntimeException e) {
            throw unavailable("the pipeline does not parse: " + e.getMessage());
        }
        if (parsed == null || !errors.isEmpty()) {
            String why = errors.isEmpty() ? "parse failed" : errors.get(0).getMessage();
            if (parsed != null) parsed.dispose();
            boolean missing = why.toLowerCase(Locale.ROOT).contains("no element");
            throw unavailable("the pipeline does not parse: " + why + (missing ? "; " + GstRuntime.INSTALL_HINT : ""));
        }
        Pipeline p;
        if (parsed instanceof Pipeline pp) {
            p = pp;
        } else {
            p = new Pipeline();
            p.add(parsed);
        }
        Element sinkElement = p.getElementByName(SINK);
        if (!(sinkElement instanceof AppSink sink)) {
            p.dispose();
            throw unavailable("the pipeline's element named '" + SINK + "' must be an appsink");
        }
        if (rtspLocation != null) {
            Element src = p.getElementByName("src");
            src.set("location", rtspLocation.toString());
            src.setAsString("protocols", transport.protocols);
            src.set("latency", latencyMs);
            src.set("tcp-timeout", 5_000_000L);
            if (credentials != null) {
                src.set("user-id", credentials.user());
                src.set("user-pw", credentials.password());
            }
        }
        sink.setCaps(new org.freedesktop.gstreamer.Caps("video/x-raw,format=RGB"));
        sink.set("max-buffers", 1);
        sink.set("drop", true);
        sink.set("sync", false);
        sink.set("emit-signals", true);
        long gen;
        synchronized (lock) {
            gen = ++generation;
            liveBase = Long.MIN_VALUE;
            latest = null;
            failure = null;
            pipeline = p;
        }
        gotFrame = false;
        liveChecked = false;
        sink.connect((AppSink.NEW_SAMPLE) s -> onSample(s, gen));
        Bus bus = p.getBus();
        bus.connect((Bus.ERROR) (source, code, message) -> onError(gen, source == null ? "?" : source.getName(), code, message));
        bus.connect((Bus.EOS) source -> fail(gen, new FrameSourceException(FrameSourceException.Kind.LOST,
                description + ": the stream ended; reconnecting")));
        StateChangeReturn r = p.play();
        if (r == StateChangeReturn.FAILURE) {
            // The bus usually says why (an ERROR posted during the state change); give it a moment to arrive.
            FrameSourceException f = awaitFailure(gen, 2000);
            lose();
            throw f != null ? f : new FrameSourceException(FrameSourceException.Kind.LOST, description + ": the pipeline would not start; retrying");
        }
        if (closed) lose();
    }

    private FrameSourceException awaitFailure(long gen, long ms) throws InterruptedException {
        long deadline = System.nanoTime() + ms * 1_000_000;
        synchronized (lock) {
            while (failure == null && generation == gen && System.nanoTime() < deadline) lock.wait(50);
            return failure;
        }
    }

    private FlowReturn onSample(AppSink sink, long gen) {
        long got = System.nanoTime();
        Sample sample = sink.pullSample();
        if (sample == null) return FlowReturn.FLUSHING;
        try {
            Structure st = sample.getCaps().getStructure(0);
            int w = st.getInteger("width"), h = st.getInteger("height");
            Buffer b = sample.getBuffer();
            long pts = b.getPresentationTimestamp();
            ByteBuffer bb = b.map(false);
            RgbU8 img;
            try {
                int size = bb.remaining(), stride = (3 * w + 3) & ~3; // GStreamer's default video row alignment (4 bytes)
                if (h > 0 && size / h >= 3 * w && size % h == 0) stride = size / h;
                if ((long) stride * (h - 1) + 3L * w > size) {
                    fail(gen, new FrameSourceException(FrameSourceException.Kind.CORRUPT_FRAME,
                            description + ": a " + w + "x" + h + " frame of only " + size + " bytes"));
                    return FlowReturn.OK;
                }
                byte[] data = new byte[size];
                bb.get(data); // the one copy: native buffer -> the frame's flat array
                img = new RgbU8(data, w, h, stride, 0);
            } finally {
                b.unmap();
            }
            long copied = System.nanoTime();
            synchronized (lock) {
                if (gen != generation) return FlowReturn.OK;
                long arrival = got;
                if (liveBase != Long.MIN_VALUE && pts >= 0) {
                    long t = liveBase + pts;
                    if (t <= got && got - t < 10_000_000_000L) arrival = t;
                }
                latest = new Handoff(img, arrival, copied, (copied - got) / 1e6);
                lock.notifyAll();
            }
            return FlowReturn.OK;
        } catch (RuntimeException e) {
            fail(gen, new FrameSourceException(FrameSourceException.Kind.CORRUPT_FRAME, description + ": unreadable frame: " + e, e));
            return FlowReturn.OK;
        } finally {
            sample.dispose();
        }
    }

    /**
     * Whether a source element of the pipeline is live (a camera, not a file). Asked of the sources
     * themselves: the pipeline's own answer comes from its sinks, and an appsink that does not sync
     * to the clock always says "not live".
     */
    private static boolean anySourceLive(Pipeline p) {
        for (Element e : p.getSources()) {
            if (e instanceof Bin) continue;
            LatencyQuery q = new LatencyQuery();
            if (e.query(q) && q.isLive()) return true;
        }
        return false;
    }

    /**
     * Once per pipeline, after its first frame (it is playing then): a live source's buffer timestamps are
     * running times on the pipeline clock (v4l2src: the driver's capture time), so base time + timestamp
     * is the clock time of capture; mapped once onto {@link System#nanoTime()}. Not for RTSP: there the
     * timestamps are the jitter buffer's estimate of the sender's timing, measured here to run up to
     * 0.85 s behind and 35 ms ahead of the real arrival, so the sink's own time is the honest one.
     * Not from a streaming thread (a query there could wait on itself).
     */
    private void checkLive() {
        liveChecked = true;
        Pipeline p;
        synchronized (lock) {
            p = pipeline;
        }
        if (p == null) return;
        try {
            if (rtspLocation != null || !anySourceLive(p)) return;
            org.freedesktop.gstreamer.Clock c = p.getClock();
            if (c == null) return;
            long base = p.getBaseTime() + (System.nanoTime() - c.getTime());
            synchronized (lock) {
                if (pipeline == p) liveBase = base;
            }
        } catch (RuntimeException notAnswered) {
            // arrival stays the sink's own time
        }
    }

    private void onError(long gen, String element, int code, String message) {
        String m = message == null ? "" : message;
        String lower = m.toLowerCase(Locale.ROOT);
        FrameSourceException e;
        if (lower.contains("unauthorized") || lower.contains("not authorized") || lower.contains("401")) {
            e = unavailable("the camera refused " + (credentials == null ? "to stream without a user name and password (give them in the URL, "
                    + "a credentials file or " + CameraCredentials.ENV_USER + " / " + CameraCredentials.ENV_PASSWORD + ")"
                    : credentials + ": wrong user name or password") + " (" + element + ": " + m + ")");
        } else if (lower.contains("missing") && lower.contains("plug")) {
            e = unavailable(element + ": " + m + "; " + GstRuntime.INSTALL_HINT);
        } else if (lower.contains("not-negotiated") || lower.contains("not negotiated")) {
            e = unavailable(element + ": " + m + " (the frames cannot be converted to RGB: add 'videoconvert' before the sink)");
        } else {
            e = new FrameSourceException(FrameSourceException.Kind.LOST, description + ": " + element + ": " + m + "; reconnecting");
        }
        fail(gen, e);
    }

    private FrameSourceException unavailable(String why) {
        return new FrameSourceException(FrameSourceException.Kind.UNAVAILABLE, description + ": " + why);
    }

    private void fail(long gen, FrameSourceException e) {
        synchronized (lock) {
            if (gen != generation) return;
            if (failure == null || failure.kind() != FrameSourceException.Kind.UNAVAILABLE) failure = e;
            lock.notifyAll();
        }
    }

    /** Tears the pipeline down (never from a streaming thread) and schedules the next attempt. */
    private void lose() {
        Pipeline p;
        synchronized (lock) {
            p = pipeline;
            pipeline = null;
            generation++;
            latest = null;
            failure = null;
            lock.notifyAll();
        }
        if (p != null) {
            try {
                p.stop();
                p.dispose();
            } catch (RuntimeException ignored) {
                // a pipeline that failed half-way
            }
        }
        backoff = backoff.isZero() ? backoffInitial : min(backoff.multipliedBy(2), backoffMax);
        retryAtNanos = System.nanoTime() + backoff.toNanos();
    }

    private static Duration min(Duration a, Duration b) {
        return a.compareTo(b) <= 0 ? a : b;
    }

    @Override
    public void close() {
        if (closed) return;
        closed = true;
        Pipeline p;
        synchronized (lock) {
            p = pipeline;
            pipeline = null;
            generation++;
            lock.notifyAll(); // a blocked grab returns CLOSED
        }
        if (p != null) {
            try {
                p.stop();
                p.dispose();
            } catch (RuntimeException ignored) {
                // already gone
            }
        }
    }
}

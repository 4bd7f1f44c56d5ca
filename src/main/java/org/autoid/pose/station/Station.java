package org.autoid.pose.station;

import org.autoid.pose.adapter.camera.Frame;
import org.autoid.pose.adapter.camera.FrameSource;
import org.autoid.pose.adapter.camera.FrameSourceException;
import org.autoid.pose.adapter.reader.ConnectionStatus;
import org.autoid.pose.adapter.reader.ReaderException;
import org.autoid.pose.adapter.reader.TagPoller;
import org.autoid.pose.adapter.reader.TagRead;
import org.autoid.pose.core.autoid.Epc;
import org.autoid.pose.core.autoid.ObjectInfo;
import org.autoid.pose.core.track.BinderConfig;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

import java.time.Duration;
import java.time.Instant;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.concurrent.ArrayBlockingQueue;
import java.util.concurrent.BlockingQueue;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicLong;

/**
 * The paper's §5.2 loop, continuously: query the reader, fetch the object's data through ONS/PML,
 * capture a frame, process it, determine the pose — and publish each outcome as an immutable
 * {@link StationEvent}.
 *
 * <p>Threads: the reader's poller ({@link TagPoller}) keeps the field of EPCs and starts lookups
 * on arrivals; lookups run on lookup threads and are cached per EPC class; the capture thread
 * grabs frames into a single slot (the newest wins, capture never waits for detection); the
 * detection thread takes the newest frame and hands it to the {@link FrameAnalyzer} (detect the
 * markers, match them to the boxes in the field); one event thread delivers all events to the
 * listeners in order. Nothing on the frame path waits for the reader or for a lookup.
 *
 * <pre>
 * Station st = new Station(StationConfig.builder(source, reader, cameraParams).build());
 * st.addListener(e -> { if (e instanceof PoseEvent p) ... });
 * st.start();  ...  st.stop();
 * </pre>
 */
public final class Station implements AutoCloseable {
    private static final Logger log = LoggerFactory.getLogger(Station.class);
    private static final StationEvent END = new CameraEvent(Instant.EPOCH, CameraEvent.State.ENDED, "", "");

    /** Counters since start. {@code captured = processed + dropped (+ one in the slot)}. */
    public record Stats(long captured, long processed, long dropped, long frameErrors, long events) {}

    private final StationConfig cfg;
    private final FrameSource source;
    private final String sourceName;
    private final List<StationListener> listeners = new CopyOnWriteArrayList<>();
    private final BlockingQueue<StationEvent> queue = new ArrayBlockingQueue<>(1024);
    private final LatestFrameSlot slot = new LatestFrameSlot();
    private final Map<String, TagRead> field = new LinkedHashMap<>();
    private final Map<String, Optional<Epc>> decoded = new ConcurrentHashMap<>();
    private final Map<String, ObjectInfoEvent> objects = new ConcurrentHashMap<>();
    private final ObjectLookup lookup;
    /** The analyzer's view of the field's EPCs and their lookups (never blocks). */
    private final FrameAnalyzer.Lookups lookups = new FrameAnalyzer.Lookups() {
        @Override
        public Optional<Epc> decode(String epcHex) {
            return Station.this.decode(epcHex);
        }

        @Override
        public LookupState state(Epc epc, String epcHex) {
            return lookup.state(epc, epcHex);
        }

        @Override
        public java.util.Collection<org.autoid.pose.core.geometry.BoxDimensions> knownBoxes() {
            java.util.Set<org.autoid.pose.core.geometry.BoxDimensions> out = new java.util.LinkedHashSet<>();
            for (ObjectInfoEvent e : objects.values()) e.info().ifPresent(i -> out.add(i.dimensions()));
            return out;
        }
    };
    /** Issue 13: antennas per tag, last read, departure reasons (what the tracker and binder need). */
    private final FieldReads reads = new FieldReads();
    private volatile boolean readerWasConnected;
    private final CountDownLatch sourceEnded = new CountDownLatch(1);
    private final AtomicLong captured = new AtomicLong(), processed = new AtomicLong(), frameErrors = new AtomicLong(),
            delivered = new AtomicLong();
    private volatile FrameEvent latest;
    private volatile CameraEvent cameraState;
    private volatile ConnectionStatus readerStatus;
    private volatile boolean running, stopped, readFailing;
    private Thread captureThread, detectThread, eventThread;
    private TagPoller poller;
    /** A read asked for on sight starts past the binder's read lag after the frame that asked, so it covers that frame's tracks. */
    private static final Duration READ_ON_SIGHT_AFTER = Duration.ofNanos(Math.round(BinderConfig.STATION.readLagS() * 1e9));

    public Station(StationConfig cfg) {
        this.cfg = cfg;
        this.source = cfg.source();
        this.sourceName = source.describe();
        this.lookup = new ObjectLookup(cfg.ons(), cfg.pml(), cfg.lookupTimeout(), cfg.lookupRetry(), e -> {
            objects.put(e.epcHex(), e);
            publish(e);
        });
        this.readerStatus = cfg.reader().status();
    }

    public StationConfig config() {
        return cfg;
    }

    /** Listeners added before {@link #start()} see every event. */
    public void addListener(StationListener l) {
        listeners.add(l);
    }

    public void removeListener(StationListener l) {
        listeners.remove(l);
    }

    public synchronized void start() {
        if (running || stopped) throw new IllegalStateException("station already started or stopped");
        running = true;
        eventThread = thread("station-events", this::deliverLoop);
        cfg.reader().addConnectionListener(s -> {
            readerStatus = s;
            if (s.state() == org.autoid.pose.adapter.reader.ConnectionState.CONNECTED) readerWasConnected = true;
            if (s.state() == org.autoid.pose.adapter.reader.ConnectionState.CONNECTED) readFailing = false;
            publish(new ReaderEvent(Instant.now(), s, ""));
        });
        StampedReader stamped = new StampedReader(cfg.reader()); // issue 13: each read stamped with its request, the safe side of the read
        poller = new TagPoller(stamped, cfg.pollPeriod(), cfg.misses(), new TagPoller.Listener() {
            @Override
            public void onArrival(TagRead tag) {
                arrived(tag);
            }

            @Override
            public void onDeparture(TagRead lastSeen) {
                departed(lastSeen, TagDepartedEvent.DEPARTED);
            }

            @Override
            public void onReaderOffline(TagRead lastSeen) {
                departed(lastSeen, TagDepartedEvent.READER_OFFLINE);
            }

            @Override
            public void onRead(java.util.Set<TagRead> seen) {
                reads.read(seen, stamped.lastRequest() != null ? stamped.lastRequest() : Instant.now());
            }

            @Override
            public void onReadFailed(ReaderException e) {
                if (!readFailing) {
                    readFailing = true;
                    publish(new ReaderEvent(Instant.now(), cfg.reader().status(), e.getMessage()));
                }
            }
        });
        poller.offlineAfter(cfg.pollPeriod().multipliedBy(cfg.misses())); // issue 13: an outage empties the field
        detectThread = thread("station-detect", this::detectLoop);
        captureThread = thread("station-capture", this::captureLoop);
        poller.start();
    }

    private static Thread thread(String name, Runnable r) {
        Thread t = new Thread(r, name);
        t.setDaemon(true);
        t.start();
        return t;
    }

    /**
     * Stops everything and closes the source and the reader; the frame in the slot is still
     * processed and every event made so far is delivered before this returns. Idempotent.
     */
    public void stop() {
        synchronized (this) {
            if (stopped) return;
            stopped = true;
            if (!running) return;
            running = false;
        }
        source.close();
        join(captureThread);
        slot.close();
        join(detectThread);
        poller.stop();
        cfg.reader().close();
        lookup.close();
        try {
            queue.put(END);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
        join(eventThread);
    }

    @Override
    public void close() {
        stop();
    }

    private static void join(Thread t) {
        if (t == null || t == Thread.currentThread()) return;
        try {
            t.join(5000);
            if (t.isAlive()) {
                log.warn("{} did not stop in 5 s; interrupting", t.getName());
                t.interrupt();
                t.join(2000);
            }
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }

    /** Waits until the source has no more frames (a folder played once) or the timeout passes. */
    public boolean awaitSourceEnd(long timeout, TimeUnit unit) throws InterruptedException {
        return sourceEnded.await(timeout, unit);
    }

    // ---- what a GUI reads at any time ----

    /** The last processed frame's event: its image, detection (markers to overlay) and results; null before the first. */
    public FrameEvent latestFrame() {
        return latest;
    }

    /** The EPCs in the reader's field now, in arrival order. */
    public List<TagRead> field() {
        synchronized (field) {
            return List.copyOf(field.values());
        }
    }

    /** The box found for this EPC (hex), if its lookup has succeeded. */
    public Optional<ObjectInfo> objectInfo(String epcHex) {
        ObjectInfoEvent e = objects.get(TagRead.normalize(epcHex));
        return e == null ? Optional.empty() : e.info();
    }

    /** The last lookup outcome per EPC (hex). */
    public Map<String, ObjectInfoEvent> lookups() {
        return Map.copyOf(objects);
    }

    public ConnectionStatus readerStatus() {
        return readerStatus;
    }

    /** The camera's last state event, null before the first frame or error. */
    public CameraEvent cameraStatus() {
        return cameraState;
    }

    public String sourceName() {
        return sourceName;
    }

    public Stats stats() {
        return new Stats(captured.get(), processed.get(), slot.droppedTotal(), frameErrors.get(), delivered.get());
    }

    // ---- threads ----

    private void departed(TagRead lastSeen, String reason) {
        reads.departed(lastSeen.epcHex(), reason);
        synchronized (field) {
            field.remove(lastSeen.epcHex());
        }
        publish(new TagDepartedEvent(Instant.now(), lastSeen, reason));
    }

    private void arrived(TagRead tag) {
        reads.arrived(tag);
        synchronized (field) {
            field.put(tag.epcHex(), tag);
        }
        Optional<Epc> epc = decode(tag.epcHex());
        readFailing = false;
        publish(new TagArrivedEvent(Instant.now(), tag, epc));
        epc.ifPresent(e -> lookup.state(e, tag.epcHex()));
    }

    private Optional<Epc> decode(String hex) {
        return decoded.computeIfAbsent(hex, h -> {
            try {
                return Optional.of(Epc.fromHex(h));
            } catch (RuntimeException e) {
                return Optional.empty();
            }
        });
    }

    private void captureLoop() {
        awaitStartup();
        while (running) {
            Frame f;
            try {
                f = source.grab();
            } catch (InterruptedException e) {
                break;
            } catch (FrameSourceException e) {
                if (!running) break;
                switch (e.kind()) {
                    case CORRUPT_FRAME -> {
                        frameErrors.incrementAndGet();
                        camera(CameraEvent.State.FRAME_ERROR, e.getMessage());
                    }
                    case LOST -> {
                        frameErrors.incrementAndGet();
                        camera(CameraEvent.State.LOST, e.getMessage());
                        pause(50);
                    }
                    case UNAVAILABLE, CLOSED -> {
                        camera(CameraEvent.State.ENDED, e.getMessage());
                        sourceEnded.countDown();
                        slot.close();
                        return;
                    }
                }
                continue;
            } catch (RuntimeException e) {
                if (!running) break;
                frameErrors.incrementAndGet();
                log.warn("frame source failed", e);
                camera(CameraEvent.State.FRAME_ERROR, sourceName + ": " + e);
                pause(100);
                continue;
            }
            captured.incrementAndGet();
            CameraEvent c = cameraState;
            if (c == null || c.state() != CameraEvent.State.STREAMING) camera(CameraEvent.State.STREAMING, "");
            slot.put(f);
        }
        slot.close();
    }

    private void awaitStartup() {
        long deadline = System.nanoTime() + cfg.startupWait().toNanos();
        while (running && System.nanoTime() < deadline) {
            List<TagRead> tags = field();
            if (!tags.isEmpty() && tags.stream().allMatch(t -> decode(t.epcHex()).map(e -> {
                LookupState s = lookup.peek(e);
                return s != null && !(s instanceof LookupState.Pending);
            }).orElse(true))) return;
            pause(10);
        }
    }

    private void camera(CameraEvent.State s, String msg) {
        CameraEvent e = new CameraEvent(Instant.now(), s, sourceName, msg);
        cameraState = e;
        publish(e);
    }

    private static void pause(long ms) {
        try {
            Thread.sleep(ms);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }

    private void detectLoop() {
        FrameAnalyzer analyzer = FrameAnalyzer.of(cfg);
        while (true) {
            LatestFrameSlot.Taken t;
            try {
                t = slot.take();
            } catch (InterruptedException e) {
                return;
            }
            if (t == null) return;
            try {
                FrameEvent e = process(analyzer, t);
                latest = e;
                processed.incrementAndGet();
                publish(e);
            } catch (RuntimeException | OutOfMemoryError e) {
                log.error("processing frame {} failed", t.frame().seq(), e);
            }
        }
    }

    /** One frame through the analyzer (§5.2 steps 3–5), timed from when it left the slot. */
    FrameEvent process(FrameAnalyzer analyzer, LatestFrameSlot.Taken t) {
        Frame f = t.frame();
        long tTake = System.nanoTime();
        FrameAnalyzer.Analysis a = analyzer.analyze(f, field(), lookups, reads);
        // issue 13: a box came into view after the last read, or a binding is held until a read: ask now, not at the next poll
        if (a.identity() != null && a.identity().bindings().awaitsRead() && poller != null)
            poller.readSoon(READ_ON_SIGHT_AFTER);
        FrameInfo.Timings tm = new FrameInfo.Timings(f.captureMs(), (tTake - f.captureNanos()) / 1e6, a.detectNanos() / 1e6,
                a.poseNanos() / 1e6, (System.nanoTime() - f.captureNanos()) / 1e6, a.regionsOnly(),
                a.identity() == null ? 0 : a.identity().nanos() / 1e6, a.changeNanos() / 1e6);
        if (a.identity() != null)
            for (org.autoid.pose.core.track.BindingEvent b : a.identity().bindings().events())
                publish(new TagBindingEvent(f.time(), b.kind() == org.autoid.pose.core.track.BindingEvent.Kind.BOUND ? "bound" : "unbound",
                        b.epc(), b.trackId(), b.rule() == null ? null : b.rule().word, b.reason()));
        ConnectionStatus rs = cfg.reader().status(); // as it is now (the listener's copy may lag)
        var state = rs == null ? null : rs.state();
        if (state == org.autoid.pose.adapter.reader.ConnectionState.CONNECTED) readerWasConnected = true;
        // not connected: after it has been (before the first connection and after close it is not an outage)
        String reader = state == null || state == org.autoid.pose.adapter.reader.ConnectionState.CONNECTED
                || state == org.autoid.pose.adapter.reader.ConnectionState.CLOSED || !readerWasConnected ? null
                : state.name().toLowerCase(java.util.Locale.ROOT);
        return FrameEvent.of(FrameInfo.of(f, a.detection(), tm, t.droppedBefore(), sourceName, reader), a.results());
    }

    private void publish(StationEvent e) {
        Thread t = eventThread;
        if (t == null || !t.isAlive()) return; // before start, or after the last delivery
        try {
            queue.put(e);
        } catch (InterruptedException ex) {
            Thread.currentThread().interrupt();
        }
    }

    private void deliverLoop() {
        while (true) {
            StationEvent e;
            try {
                e = queue.take();
            } catch (InterruptedException ex) {
                return;
            }
            if (e == END) return;
            for (StationListener l : listeners) {
                try {
                    l.onEvent(e);
                } catch (RuntimeException ex) {
                    log.error("station listener failed on {}", e.getClass().getSimpleName(), ex);
                }
            }
            delivered.incrementAndGet();
        }
    }
}

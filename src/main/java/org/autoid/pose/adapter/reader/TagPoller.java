package org.autoid.pose.adapter.reader;

import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

import java.time.Duration;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.concurrent.Executors;
import java.util.concurrent.ScheduledExecutorService;
import java.util.concurrent.TimeUnit;

/**
 * Reads a {@link TagReader} every period on one scheduled thread and turns the snapshots into
 * arrivals and departures. A tag departs after {@code missesBeforeDeparture} consecutive
 * successful reads without it; failed reads (timeouts, a lost link) count for nothing, so a
 * pulled cable does not look like every box leaving. {@code EVT:TAG} reports count as
 * sightings too. Reconnection with back-off is the reader's job ({@link BriReader}); the
 * poller just keeps calling. {@link #stop()} is clean and idempotent.
 */
public final class TagPoller implements AutoCloseable {
    private static final Logger log = LoggerFactory.getLogger(TagPoller.class);

    public static final Duration DEFAULT_PERIOD = Duration.ofMillis(250);
    public static final int DEFAULT_MISSES = 3;
    private static final long MIN_GAP_NANOS = 50_000_000L;

    /** What the poller reports; called on the poller thread. */
    public interface Listener {
        void onArrival(TagRead tag);

        /** {@code lastSeen} is the tag's last sighting (its time is when it was last read). */
        void onDeparture(TagRead lastSeen);

        /** A read failed; the poller carries on. */
        default void onReadFailed(ReaderException e) {}

        /**
         * A read succeeded with these sightings (one per EPC and antenna: a tag two antennas see is
         * there twice), before its arrivals and departures are reported. What antenna zones need.
         */
        default void onRead(Set<TagRead> seen) {}

        /**
         * No read has succeeded for as long as the departure rule waits ({@code misses × period}):
         * the tag is taken out of the field, because an outage must not keep boxes present forever
         * (issue 13). Default: an ordinary departure.
         */
        default void onReaderOffline(TagRead lastSeen) {
            onDeparture(lastSeen);
        }
    }

    private final TagReader reader;
    private final Duration period;
    private final int missesBeforeDeparture;
    private final Listener listener;
    private final TagListener eventSighting = this::sighted;

    private final Map<String, TagRead> present = new LinkedHashMap<>();
    private final Map<String, Integer> misses = new LinkedHashMap<>();
    private long lastSuccessNanos = System.nanoTime();
    private long offlineAfterNanos = Long.MAX_VALUE;
    private ScheduledExecutorService executor;
    private volatile Thread pollerThread;
    private boolean stopped;
    private boolean extraPending, lastReadFailed;
    private long lastStartNanos = System.nanoTime() - 1_000_000_000_000L; // no read yet: long ago
    private int extraReads;

    public TagPoller(TagReader reader, Listener listener) {
        this(reader, DEFAULT_PERIOD, DEFAULT_MISSES, listener);
    }

    public TagPoller(TagReader reader, Duration period, int missesBeforeDeparture, Listener listener) {
        if (period.isZero() || period.isNegative()) throw new IllegalArgumentException("period > 0");
        if (missesBeforeDeparture < 1) throw new IllegalArgumentException("missesBeforeDeparture >= 1");
        this.reader = reader;
        this.period = period;
        this.missesBeforeDeparture = missesBeforeDeparture;
        this.listener = listener;
    }

    /**
     * After this long without a successful read every present tag leaves through
     * {@link Listener#onReaderOffline} (the station sets the departure rule's time, misses × period;
     * by default never: failed reads count for nothing). Call before {@link #start()}.
     */
    public synchronized TagPoller offlineAfter(Duration d) {
        offlineAfterNanos = d.toNanos();
        return this;
    }

    public synchronized void start() {
        if (executor != null || stopped) throw new IllegalStateException("poller already started or stopped");
        executor = Executors.newSingleThreadScheduledExecutor(r -> {
            Thread t = new Thread(r, "tag-poller");
            t.setDaemon(true);
            pollerThread = t;
            return t;
        });
        reader.addTagListener(eventSighting);
        executor.scheduleWithFixedDelay(this::cycle, 0, period.toMillis(), TimeUnit.MILLISECONDS);
    }

    /** Stops polling and waits for the current read to finish; does not close the reader. */
    public void stop() {
        ScheduledExecutorService ex;
        synchronized (this) {
            if (stopped) return;
            stopped = true;
            ex = executor;
        }
        reader.removeTagListener(eventSighting);
        if (ex == null) return;
        ex.shutdown();
        if (Thread.currentThread() == pollerThread) return; // stop() from a listener: the cycle ends by itself
        try {
            if (!ex.awaitTermination(5, TimeUnit.SECONDS)) {
                log.warn("poller did not stop within 5 s; interrupting");
                ex.shutdownNow();
            }
        } catch (InterruptedException e) {
            ex.shutdownNow();
            Thread.currentThread().interrupt();
        }
    }

    @Override
    public void close() {
        stop();
    }

    /** The tags currently counted as present. */
    /** The poller's thread (null before start); for tests. */
    Thread thread() {
        return pollerThread;
    }

    public synchronized Set<TagRead> present() {
        return Set.copyOf(present.values());
    }

    private void cycle() {
        cycle(true);
    }

    /**
     * Asks for a read soon, between the polls (issue 13: the station does when a box came into view after the last
     * read, so its tag need not wait for the next poll to be known). The read starts {@code after} from now, and no sooner
     * than 50 ms (or a fifth of a shorter period) after the last read started, so a busy table cannot hammer the reader. Never blocks; ignored before {@link #start()}, after
     * {@link #stop()}, while an extra read is already pending and while reads fail (an extra read cannot bring back a reader that is down). An extra read reports its
     * sightings and arrivals like a poll but counts no misses, so departures keep the poll's timing.
     *
     * @return whether a read was asked for
     */
    public boolean readSoon(Duration after) {
        ScheduledExecutorService ex;
        long delay;
        synchronized (this) {
            ex = executor;
            if (ex == null || stopped || extraPending || lastReadFailed) return false;
            extraPending = true;
            delay = Math.max(after.toNanos(), lastStartNanos + Math.min(period.toNanos() / 5, MIN_GAP_NANOS) - System.nanoTime());
        }
        try {
            ex.schedule(() -> {
                synchronized (this) {
                    extraPending = false;
                }
                cycle(false);
            }, delay, TimeUnit.NANOSECONDS);
            return true;
        } catch (java.util.concurrent.RejectedExecutionException e) { // stopped meanwhile
            return false;
        }
    }

    /** How many extra reads {@link #readSoon} has made. */
    public synchronized int extraReads() {
        return extraReads;
    }

    private void cycle(boolean poll) {
        if (isStopped()) return;
        Set<TagRead> seen;
        synchronized (this) {
            lastStartNanos = System.nanoTime();
            if (!poll) extraReads++;
        }
        try {
            seen = reader.read();
        } catch (ReaderException e) {
            synchronized (this) {
                lastReadFailed = true;
            }
            log.debug("read failed: {}", e.getMessage());
            safely(() -> listener.onReadFailed(e));
            offlineCheck();
            return;
        } catch (RuntimeException e) {
            log.error("read failed unexpectedly", e);
            return;
        }
        synchronized (this) {
            lastSuccessNanos = System.nanoTime();
            lastReadFailed = false;
        }
        Set<TagRead> read = seen;
        safely(() -> listener.onRead(read));
        if (poll) update(seen);
        else for (TagRead t : seen) sighted(t);
    }

    /** After the departure rule's time without a successful read, every tag leaves (reason: reader offline). */
    private synchronized void offlineCheck() {
        if (present.isEmpty() || System.nanoTime() - lastSuccessNanos < offlineAfterNanos) return;
        for (String epc : List.copyOf(present.keySet())) {
            TagRead last = present.remove(epc);
            misses.remove(epc);
            safely(() -> listener.onReaderOffline(last));
        }
    }

    private synchronized boolean isStopped() {
        return stopped;
    }

    private synchronized void update(Set<TagRead> seen) {
        for (TagRead t : seen) sighted(t);
        Set<String> seenEpcs = new java.util.HashSet<>();
        for (TagRead t : seen) seenEpcs.add(t.epcHex());
        for (String epc : List.copyOf(present.keySet())) {
            if (seenEpcs.contains(epc)) continue;
            int m = misses.merge(epc, 1, Integer::sum);
            if (m >= missesBeforeDeparture) {
                TagRead last = present.remove(epc);
                misses.remove(epc);
                safely(() -> listener.onDeparture(last));
            }
        }
    }

    private synchronized void sighted(TagRead t) {
        boolean isNew = !present.containsKey(t.epcHex());
        present.put(t.epcHex(), t);
        misses.put(t.epcHex(), 0);
        if (isNew) safely(() -> listener.onArrival(t));
    }

    private void safely(Runnable r) {
        try {
            r.run();
        } catch (RuntimeException e) {
            log.error("poller listener failed", e);
        }
    }
}

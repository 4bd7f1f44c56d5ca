package org.autoid.pose.adapter.mqtt;

import java.time.Duration;
import java.util.ArrayDeque;
import java.util.Deque;
import java.util.concurrent.locks.Condition;
import java.util.concurrent.locks.ReentrantLock;

/**
 * The station's bounded publish queue (QoS 1). While the broker is unreachable the station
 * keeps working and its messages wait here, delivered in order on reconnect; when the queue is
 * full the oldest waiting message is dropped and counted ({@link #overflowed()}), never silently
 * (the caller reports it). A message leaves only when the broker has acknowledged it; one whose
 * publish fails goes back to the front.
 *
 * <p>A PUBACK means the broker has the message in memory, not that it reached the subscriber: a
 * broker killed (not stopped) before saving loses what it acknowledged since its last save. So
 * acknowledged messages are kept for {@code replayWindow} and sent again after every reconnect;
 * the aggregator drops the copies by (station, seq). Delivery is at least once; exactly once
 * after dedup.
 */
public final class Outbox implements AutoCloseable {
    private record Item(String topic, byte[] payload, long ackedNanos) {
        Item acked(long t) {
            return new Item(topic, payload, t);
        }
    }

    private final MqttLink link;
    private final int capacity;
    private final int maxInFlight;
    private final long replayNanos;
    private final ReentrantLock lock = new ReentrantLock();
    private final Condition changed = lock.newCondition();
    private final Deque<Item> pending = new ArrayDeque<>();
    private final Deque<Item> history = new ArrayDeque<>();
    private final java.util.concurrent.atomic.AtomicInteger pumping = new java.util.concurrent.atomic.AtomicInteger();
    /**
     * All outboxes publish from these few threads (one pass per outbox at a time, so each
     * station's order holds): never from the client's own completion callbacks (publishing from
     * inside them made the HiveMQ client hold messages back for seconds), and without a thread per
     * station.
     */
    private static final java.util.concurrent.ExecutorService SENDER = java.util.concurrent.Executors.newFixedThreadPool(
            Math.max(4, Runtime.getRuntime().availableProcessors()), new java.util.concurrent.ThreadFactory() {
                private final java.util.concurrent.atomic.AtomicInteger n = new java.util.concurrent.atomic.AtomicInteger();

                @Override
                public Thread newThread(Runnable r) {
                    Thread t = new Thread(r, "mqtt-outbox-" + n.incrementAndGet());
                    t.setDaemon(true);
                    return t;
                }
            });
    private int inFlight;
    private long offered, acked, overflowed, replayed, failures;
    private volatile boolean closed;

    /**
     * No thread of its own: an offered message, an acknowledgement or a (re)connection schedules a
     * pass on the one sender thread all outboxes share, which sends what the in-flight window allows.
     *
     * @param capacity     most messages waiting (not counting those in flight)
     * @param maxInFlight  most unacknowledged publishes at once
     * @param replayWindow how long acknowledged messages are kept to be sent again after a reconnect (zero: never)
     */
    public Outbox(MqttLink link, int capacity, int maxInFlight, Duration replayWindow, String name) {
        if (capacity < 1 || maxInFlight < 1) throw new IllegalArgumentException("queue size and in-flight window must be >= 1");
        this.link = link;
        this.capacity = capacity;
        this.maxInFlight = maxInFlight;
        this.replayNanos = replayWindow.toNanos();
        link.onConnected(() -> {
            replay();
            pump();
        });
    }

    /** Queues a QoS 1 message. Returns false when the queue was full and its oldest message was dropped for it. */
    public boolean offer(String topic, byte[] payload) {
        boolean dropped = false;
        lock.lock();
        try {
            offered++;
            if (pending.size() >= capacity) {
                pending.pollFirst();
                overflowed++;
                dropped = true;
            }
            pending.addLast(new Item(topic, payload, 0));
        } finally {
            lock.unlock();
        }
        pump();
        return !dropped;
    }

    /** Sends, on the sender thread, while connected, something waits and the window has room. */
    private void pump() {
        if (pumping.getAndIncrement() != 0) return; // a pass is already scheduled or running: it will see this too
        SENDER.execute(this::pumpPass);
    }

    private void pumpPass() {
        int missed = 1;
        do {
            Item it;
            while ((it = takeOne()) != null) {
                final Item item = it;
                link.publish(item.topic(), item.payload(), 1, false).whenComplete((v, ex) -> done(item, ex));
            }
            missed = pumping.addAndGet(-missed);
        } while (missed != 0);
    }

    private Item takeOne() {
        lock.lock();
        try {
            if (closed || !link.isConnected() || pending.isEmpty() || inFlight >= maxInFlight) return null;
            inFlight++;
            return pending.pollFirst();
        } finally {
            lock.unlock();
        }
    }

    private void done(Item item, Throwable ex) {
        lock.lock();
        try {
            inFlight--;
            if (ex != null) {
                failures++;
                pending.addFirst(item); // again, first; may now be ahead of a replayed copy: dedup sorts it out
            } else {
                acked++;
                if (replayNanos > 0) {
                    long now = System.nanoTime();
                    history.addLast(item.acked(now));
                    while (!history.isEmpty() && (now - history.peekFirst().ackedNanos() > replayNanos || history.size() > capacity)) {
                        history.pollFirst();
                    }
                }
            }
            changed.signalAll();
        } finally {
            lock.unlock();
        }
        if (ex != null && link.isConnected()) {
            // a publish refused while connected: do not spin on it; the next offer, ack or connection sends it again
            return;
        }
        pump();
    }

    /** On every connection: what the broker acknowledged within the replay window goes out again, ahead of the rest. */
    private void replay() {
        lock.lock();
        try {
            long now = System.nanoTime();
            var it = history.descendingIterator();
            while (it.hasNext()) {
                Item h = it.next();
                if (now - h.ackedNanos() > replayNanos || pending.size() >= capacity) break;
                pending.addFirst(h);
                replayed++;
            }
            history.clear();
            changed.signalAll();
        } finally {
            lock.unlock();
        }
    }

    /** Waits until nothing is waiting or in flight; false on timeout. */
    public boolean drain(Duration timeout) throws InterruptedException {
        long end = System.nanoTime() + timeout.toNanos();
        lock.lock();
        try {
            while (!pending.isEmpty() || inFlight > 0) {
                long left = end - System.nanoTime();
                if (left <= 0) return false;
                changed.awaitNanos(Math.min(left, 100_000_000L));
            }
            return true;
        } finally {
            lock.unlock();
        }
    }

    public record Stats(long offered, long acked, long waiting, long inFlight, long overflowed, long replayed, long failures) {}

    public Stats stats() {
        lock.lock();
        try {
            return new Stats(offered, acked, pending.size(), inFlight, overflowed, replayed, failures);
        } finally {
            lock.unlock();
        }
    }

    public long overflowed() {
        lock.lock();
        try {
            return overflowed;
        } finally {
            lock.unlock();
        }
    }

    @Override
    public void close() {
        closed = true;
        lock.lock();
        try {
            changed.signalAll();
        } finally {
            lock.unlock();
        }
    }
}

package org.autoid.pose.adapter.reader;

import org.autoid.pose.adapter.reader.sim.BriSimulator;
import org.autoid.pose.adapter.reader.sim.SimTag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;

import java.io.IOException;
import java.time.Duration;
import java.time.Instant;
import java.util.ArrayDeque;
import java.util.Deque;
import java.util.List;
import java.util.Set;
import java.util.concurrent.BlockingQueue;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.LinkedBlockingQueue;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicInteger;

import static org.assertj.core.api.Assertions.assertThat;

@Timeout(20)
class TagPollerTest {
    static final String A = "3005FB63AC1F3681EC880468";
    static final String B = "35000000A0000000000004D2";

    /** A reader that plays back a script of results (a set, or null for a failed read), then empty reads. */
    static final class ScriptedReader implements TagReader {
        final Deque<Set<String>> script = new ArrayDeque<>();
        final AtomicInteger reads = new AtomicInteger();
        final List<TagListener> listeners = new CopyOnWriteArrayList<>();
        volatile Set<String> afterScript = Set.of();

        ScriptedReader then(String... epcs) {
            script.add(Set.of(epcs));
            return this;
        }

        ScriptedReader fails() {
            script.add(Set.of("FAIL"));
            return this;
        }

        @Override
        public synchronized Set<TagRead> read() throws ReaderException {
            reads.incrementAndGet();
            Set<String> next = script.poll();
            if (next == null) next = afterScript;
            if (next.contains("FAIL")) throw new ReaderException("scripted failure", true);
            return next.stream().map(e -> new TagRead(e, 1, Instant.now())).collect(java.util.stream.Collectors.toSet());
        }

        synchronized boolean done() {
            return script.isEmpty();
        }

        @Override public void addTagListener(TagListener l) { listeners.add(l); }
        @Override public void removeTagListener(TagListener l) { listeners.remove(l); }
        @Override public void addConnectionListener(ConnectionListener l) {}
        @Override public void removeConnectionListener(ConnectionListener l) {}
        @Override public ConnectionStatus status() { return new ConnectionStatus(ConnectionState.CONNECTED, "", Instant.now()); }
        @Override public void close() {}
    }

    static final class Recorder implements TagPoller.Listener {
        final BlockingQueue<String> events = new LinkedBlockingQueue<>();
        final AtomicInteger failures = new AtomicInteger();

        @Override public void onArrival(TagRead t) { events.add("arrival " + t.epcHex()); }
        @Override public void onDeparture(TagRead t) { events.add("departure " + t.epcHex()); }
        @Override public void onReadFailed(ReaderException e) { failures.incrementAndGet(); }

        String next() throws InterruptedException {
            String e = events.poll(3, TimeUnit.SECONDS);
            assertThat(e).as("an event within 3 s").isNotNull();
            return e;
        }
    }

    static void awaitDone(ScriptedReader r) throws InterruptedException {
        long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(3);
        while (!r.done() && System.nanoTime() < deadline) Thread.sleep(5);
        assertThat(r.done()).isTrue();
        int n = r.reads.get();
        while (r.reads.get() < n + 3 && System.nanoTime() < deadline) Thread.sleep(5); // a few more cycles
    }

    @Test
    void arrivalsAndDeparturesAfterTheConfiguredMisses() throws Exception {
        ScriptedReader r = new ScriptedReader().then(A).then().then(A, B).then(B).then(B).then(B);
        Recorder rec = new Recorder();
        TagPoller p = new TagPoller(r, Duration.ofMillis(2), 2, rec);
        p.start();
        awaitDone(r);
        // A: seen, missed once, seen again, then missed twice -> gone; B leaves at the end after 2 empty reads
        assertThat(rec.next()).isEqualTo("arrival " + A);
        assertThat(rec.next()).isEqualTo("arrival " + B);
        assertThat(rec.next()).isEqualTo("departure " + A);
        assertThat(rec.next()).isEqualTo("departure " + B);
        p.stop();
        assertThat(rec.events).isEmpty();
    }

    @Test
    void failedReadsAreNotMisses() throws Exception {
        ScriptedReader r = new ScriptedReader().then(A).fails().fails().fails().fails().then(A);
        r.afterScript = Set.of(A); // A stays in view after the script
        Recorder rec = new Recorder();
        TagPoller p = new TagPoller(r, Duration.ofMillis(2), 2, rec);
        p.start();
        awaitDone(r);
        p.stop();
        assertThat(rec.events).containsExactly("arrival " + A);
        assertThat(rec.failures.get()).isEqualTo(4);
    }

    @Test
    void eventReportsCountAsSightings() throws Exception {
        ScriptedReader r = new ScriptedReader();
        Recorder rec = new Recorder();
        TagPoller p = new TagPoller(r, Duration.ofMillis(5), 3, rec);
        p.start();
        r.listeners.forEach(l -> l.onTag(new TagRead(B, 2, Instant.now())));
        assertThat(rec.next()).isEqualTo("arrival " + B);
        assertThat(rec.next()).isEqualTo("departure " + B); // not seen by the reads that follow
        p.stop();
        assertThat(r.listeners).isEmpty();
    }

    @Test
    void stopIsCleanAndIdempotentAlsoFromAListener() throws Exception {
        ScriptedReader r = new ScriptedReader().then(A);
        AtomicInteger arrivals = new AtomicInteger();
        TagPoller[] holder = new TagPoller[1];
        holder[0] = new TagPoller(r, Duration.ofMillis(2), 1, new TagPoller.Listener() {
            @Override public void onArrival(TagRead t) { arrivals.incrementAndGet(); holder[0].stop(); }
            @Override public void onDeparture(TagRead t) { }
        });
        holder[0].start();
        long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(3);
        while (arrivals.get() == 0 && System.nanoTime() < deadline) Thread.sleep(2);
        assertThat(arrivals.get()).isEqualTo(1);
        holder[0].stop();
        holder[0].stop();
        int reads = r.reads.get();
        Thread.sleep(30);
        assertThat(r.reads.get()).isEqualTo(reads);
        Thread t = holder[0].thread();
        t.join(2000);
        assertThat(t.isAlive()).isFalse();
    }

    @Test
    void aReadSoonIsAnExtraReadThatBringsArrivalsAndCountsNoMisses() throws Exception {
        // one poll in an hour: every read after the first is an extra one
        ScriptedReader r = new ScriptedReader().then(A).then().then().then(A, B);
        Recorder rec = new Recorder();
        TagPoller p = new TagPoller(r, Duration.ofHours(1), 1, rec);
        assertThat(p.readSoon(Duration.ZERO)).as("before start").isFalse();
        p.start();
        assertThat(rec.next()).isEqualTo("arrival " + A);
        assertThat(p.readSoon(Duration.ofMillis(300))).isTrue();
        assertThat(p.readSoon(Duration.ZERO)).as("one extra read pending at a time").isFalse();
        awaitReads(r, 2);
        assertThat(p.readSoon(Duration.ZERO)).isTrue();
        awaitReads(r, 3);
        // two reads without A, one miss allowed: a poll would have let A depart, the extra reads do not
        assertThat(p.present()).extracting(TagRead::epcHex).containsExactly(A);
        assertThat(p.readSoon(Duration.ZERO)).isTrue();
        assertThat(rec.next()).isEqualTo("arrival " + B);
        assertThat(p.extraReads()).isEqualTo(3);
        p.stop();
        assertThat(p.readSoon(Duration.ZERO)).as("after stop").isFalse();
        assertThat(rec.events).isEmpty();
    }

    @Test
    void noReadSoonWhileReadsFail() throws Exception {
        ScriptedReader r = new ScriptedReader().fails();
        Recorder rec = new Recorder();
        TagPoller p = new TagPoller(r, Duration.ofHours(1), 1, rec);
        p.start();
        long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(60);
        while (rec.failures.get() == 0 && System.nanoTime() < deadline) Thread.sleep(5);
        assertThat(rec.failures.get()).isEqualTo(1);
        assertThat(p.readSoon(Duration.ZERO)).as("the reader is down: an extra read would not bring it back").isFalse();
        p.stop();
        assertThat(r.reads.get()).isEqualTo(1);
    }

    static void awaitReads(ScriptedReader r, int n) throws InterruptedException {
        long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(60);
        while (r.reads.get() < n && System.nanoTime() < deadline) Thread.sleep(5);
        assertThat(r.reads.get()).isGreaterThanOrEqualTo(n);
    }

    @Test
    void pollsTheSimulatorAndRidesOutAReconnect() throws Exception {
        try (BriSimulator sim = new BriSimulator()) {
            boolean[] up = {false};
            BriReader reader = new BriReader(() -> {
                if (!up[0]) throw new IOException("simulator is down");
                return sim.connectInProcess();
            }, ReaderTransportContract.testConfig(), "sim");
            List<ConnectionState> states = new CopyOnWriteArrayList<>();
            reader.addConnectionListener(s -> states.add(s.state()));
            Recorder rec = new Recorder();
            TagPoller p = new TagPoller(reader, Duration.ofMillis(20), 2, rec);
            p.start();
            long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(5);
            while (rec.failures.get() == 0 && System.nanoTime() < deadline) Thread.sleep(5);
            assertThat(rec.failures.get()).as("a failed read while the simulator is down").isPositive();
            up[0] = true;
            sim.addTag(SimTag.of(A, 1));
            assertThat(rec.next()).isEqualTo("arrival " + A);
            assertThat(p.present()).extracting(TagRead::epcHex).containsExactly(A);
            sim.disconnectAll(); // the link drops; the reader reconnects; A stays present meanwhile
            sim.setTags(List.of(SimTag.of(A, 1), SimTag.of(B, 2)));
            assertThat(rec.next()).isEqualTo("arrival " + B);
            sim.removeTag(A);
            assertThat(rec.next()).isEqualTo("departure " + A);
            p.stop();
            reader.close();
            assertThat(states).containsSubsequence(ConnectionState.RECONNECTING, ConnectionState.CONNECTED,
                    ConnectionState.RECONNECTING, ConnectionState.CONNECTED, ConnectionState.CLOSED);
        }
    }
}

package org.autoid.pose.site;

import org.autoid.pose.adapter.mqtt.MosquittoBroker;
import org.autoid.pose.core.site.SiteTransform;
import org.autoid.pose.testing.Mosquitto;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.nio.file.Path;
import java.time.Duration;
import java.time.Instant;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.atomic.AtomicBoolean;

import static org.assertj.core.api.Assertions.assertThat;
import static org.autoid.pose.site.SiteTesting.await;
import static org.autoid.pose.site.SiteTesting.okLine;

/** The broker killed (SIGKILL, no time to save) and restarted while two stations publish: every event arrives exactly once after dedup. */
class SiteBrokerRestartTest {
    @TempDir Path dir;

    @Test
    void everyEventPublishedIsReceivedExactlyOnceAfterDedup() throws Exception {
        MosquittoBroker broker = Mosquitto.start(dir.resolve("broker"), null);
        List<String> log = new CopyOnWriteArrayList<>();
        Map<String, Integer> accepted = new ConcurrentHashMap<>();
        try {
            SiteAggregator agg = new SiteAggregator(SiteAggregator.Config.of(broker.url(), "restart"), log::add);
            agg.addListener(new SiteListener() {
                @Override
                public void accepted(String station, long seq, Instant t, boolean tag) {
                    accepted.merge(station + "#" + seq, 1, Integer::sum);
                }
            });
            agg.start();
            assertThat(agg.link().awaitConnected(Duration.ofSeconds(60))).isTrue();
            List<StationLink> stations = List.of(
                    SiteTesting.station(broker.url(), "restart", "a", dir, SiteTransform.IDENTITY, log),
                    SiteTesting.station(broker.url(), "restart", "b", dir, new SiteTransform(1, 0, 0), log));
            stations.forEach(StationLink::start);
            Map<String, List<Long>> sent = new HashMap<>();
            AtomicBoolean running = new AtomicBoolean(true);
            List<Thread> gens = new ArrayList<>();
            for (StationLink s : stations) {
                List<Long> mine = new CopyOnWriteArrayList<>();
                sent.put(s.config().station(), mine);
                Thread t = new Thread(() -> {
                    int i = 0;
                    while (running.get()) {
                        mine.add(s.publishEvent(okLine("urn:epc:id:gid:95100000.12345." + (i % 3 + 1), 0.05, 0, i % 360, 1, 0.9, Instant.now())));
                        i++;
                        try {
                            Thread.sleep(5);
                        } catch (InterruptedException e) {
                            return;
                        }
                    }
                });
                t.start();
                gens.add(t);
            }
            await("traffic before the kill", () -> accepted.size() > 300);
            Thread.sleep(1500); // lets the broker's autosave (every 1 s) write the aggregator's session at least once: not a timing assumption of the check
            broker.kill();
            int atKill = sent.values().stream().mapToInt(List::size).sum();
            await("stations queue while the broker is gone", () -> sent.values().stream().mapToInt(List::size).sum() > atKill + 100);
            broker.start();
            await("traffic after the restart", () -> accepted.size() > atKill + 300);
            running.set(false);
            for (Thread t : gens) t.join();
            for (StationLink s : stations) s.close(Duration.ofSeconds(60));
            int total = sent.values().stream().mapToInt(List::size).sum();
            List<String> expected = new ArrayList<>();
            sent.forEach((st, seqs) -> seqs.forEach(q -> expected.add(st + "#" + q)));
            try {
                await("every event received", () -> accepted.size() >= total);
            } catch (AssertionError e) {
                List<String> missing = expected.stream().filter(k -> !accepted.containsKey(k)).toList();
                throw new AssertionError(e.getMessage() + ": " + missing.size() + " of " + total + " missing, e.g. "
                        + missing.subList(0, Math.min(20, missing.size())) + "; stations " + stations.get(0).stats() + " "
                        + stations.get(1).stats() + "; log " + log);
            }
            assertThat(accepted.keySet()).containsExactlyInAnyOrderElementsOf(expected);
            assertThat(accepted.values()).allMatch(n -> n == 1);
            assertThat(stations.get(0).stats().overflowed() + stations.get(1).stats().overflowed()).isZero();
            System.out.printf("broker restart: %d sent, %d received once, %d duplicates dropped, %d replayed%n", total, accepted.size(),
                    agg.stats().duplicates(), stations.get(0).stats().replayed() + stations.get(1).stats().replayed());
            agg.close();
        } finally {
            broker.close();
        }
    }

    /**
     * The hard case for a broker without a write-ahead log: the aggregator is away, the broker has
     * acknowledged and queued messages for it, and is SIGKILLed before its next save. The stations'
     * replay of what was acknowledged in the last 10 s makes up for it.
     */
    @Test
    void messagesQueuedForAnAbsentAggregatorSurviveABrokerKilledBeforeItSaved() throws Exception {
        MosquittoBroker broker = Mosquitto.start(dir.resolve("broker2"), null);
        List<String> log = new CopyOnWriteArrayList<>();
        try {
            SiteAggregator first = new SiteAggregator(SiteAggregator.Config.of(broker.url(), "absent"), log::add);
            first.start();
            assertThat(first.link().awaitConnected(Duration.ofSeconds(60))).isTrue();
            Thread.sleep(1500); // the broker's autosave (1 s) writes the aggregator's session: the premise of the case
            first.close();
            StationLink st = SiteTesting.station(broker.url(), "absent", "a", dir, SiteTransform.IDENTITY, log);
            st.start();
            List<Long> sent = new ArrayList<>();
            for (int i = 0; i < 300; i++) sent.add(st.publishEvent(okLine("urn:epc:id:gid:95100000.12345.1", 0.05, 0, i, 1, 0.9, Instant.now())));
            await("acknowledged by the broker", () -> st.stats().acked() == 300);
            broker.kill();
            broker.start();
            Map<Long, Integer> got = new ConcurrentHashMap<>();
            SiteAggregator again = new SiteAggregator(SiteAggregator.Config.of(broker.url(), "absent"), log::add);
            again.addListener(new SiteListener() {
                @Override
                public void accepted(String station, long seq, Instant t, boolean tag) {
                    got.merge(seq, 1, Integer::sum);
                }
            });
            again.start();
            await("every event, after the restart", () -> got.keySet().containsAll(sent));
            assertThat(got.values()).allMatch(n -> n == 1);
            System.out.printf("absent aggregator, broker killed: %d sent, %d received once, %d replayed by the station%n", sent.size(),
                    got.size(), st.stats().replayed());
            st.close();
            again.close();
        } finally {
            broker.close();
        }
    }
}

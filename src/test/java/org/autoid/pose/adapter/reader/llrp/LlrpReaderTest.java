package org.autoid.pose.adapter.reader.llrp;

import org.autoid.pose.adapter.reader.ConnectionState;
import org.autoid.pose.adapter.reader.ReaderException;
import org.autoid.pose.adapter.reader.TagPoller;
import org.autoid.pose.adapter.reader.TagRead;
import org.autoid.pose.adapter.reader.sim.SimFault;
import org.autoid.pose.adapter.reader.sim.SimTag;
import org.autoid.pose.adapter.reader.sim.SimTcpServer;
import org.autoid.pose.adapter.reader.sim.llrp.LlrpSimConnection;
import org.autoid.pose.adapter.reader.sim.llrp.LlrpSimulator;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.EnumSource;

import java.time.Duration;
import java.util.ArrayList;
import java.util.Collections;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.function.BooleanSupplier;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

/** The LLRP driver against the LLRP simulator over TCP on 127.0.0.1 (a free port instead of 5084). */
class LlrpReaderTest {
    static final String A = "3005FB63AC1F3681EC880468";
    static final String B = "35000000A0000000000004D2";
    static final String C = "300000000000000000000099";
    static final Duration DEADLINE = Duration.ofSeconds(30);

    LlrpSimulator sim;
    SimTcpServer server;
    int port;
    LlrpReader reader;
    final List<String> states = new CopyOnWriteArrayList<>();

    @BeforeEach
    void start() throws Exception {
        sim = new LlrpSimulator();
        server = sim.listenTcp(0);
        port = server.port();
    }

    @AfterEach
    void stop() {
        if (reader != null) reader.close();
        if (sim != null) sim.close();
    }

    static LlrpReaderConfig fast() {
        return LlrpReaderConfig.defaults().withResponseTimeout(Duration.ofMillis(1500))
                .withKeepalive(Duration.ofMillis(100), Duration.ofMillis(2000))
                .withBackoff(Duration.ofMillis(20), Duration.ofMillis(200));
    }

    LlrpReader reader(LlrpReaderConfig config) {
        reader = LlrpReader.tcp("127.0.0.1:" + port, config);
        reader.addConnectionListener(s -> states.add(s.state() + " " + s.reason()));
        return reader;
    }

    /** Reads until {@code done} says so, tolerating failed reads; returns every read seen. */
    static Map<String, TagRead> readUntil(LlrpReader r, java.util.function.Predicate<Map<String, TagRead>> done) throws Exception {
        Map<String, TagRead> seen = new HashMap<>();
        long end = System.nanoTime() + DEADLINE.toNanos();
        while (System.nanoTime() < end) {
            try {
                for (TagRead t : r.read()) seen.put(t.epcHex(), t);
            } catch (ReaderException e) {
                // reconnecting: keep going
            }
            if (done.test(seen)) return seen;
            Thread.sleep(20);
        }
        throw new AssertionError("condition not met within " + DEADLINE + "; seen " + seen.keySet() + ", states " + r.status());
    }

    static void await(BooleanSupplier c, String what) throws InterruptedException {
        long end = System.nanoTime() + DEADLINE.toNanos();
        while (!c.getAsBoolean()) {
            if (System.nanoTime() > end) throw new AssertionError("timed out waiting for " + what);
            Thread.sleep(10);
        }
    }

    @Test
    void readsTagsOnTheChosenAntennasWithRssiAndTime() throws Exception {
        sim.setTags(List.of(SimTag.of(A, 1), SimTag.of(B, 2), SimTag.of(C, 3)));
        LlrpReader r = reader(fast().withAntennas(List.of(1, 2)));
        r.connect();
        assertThat(r.status().state()).isEqualTo(ConnectionState.CONNECTED);
        assertThat(r.identity()).contains(LlrpSimulator.FIRMWARE).contains("4 antennas");
        java.time.Instant before = java.time.Instant.now().minusSeconds(5);
        Map<String, TagRead> seen = readUntil(r, m -> m.containsKey(A) && m.containsKey(B));
        assertThat(seen.get(A).antenna()).isEqualTo(1);
        assertThat(seen.get(B).antenna()).isEqualTo(2);
        assertThat(seen.get(A).peakRssi()).isPresent();
        assertThat(seen.get(A).peakRssi().getAsInt()).isBetween(-75, -40);
        assertThat(seen.get(A).time()).isAfter(before);
        // a tag on antenna 3 is not in the ROSpec, so never reported
        for (int i = 0; i < 10; i++) assertThat(r.read()).extracting(TagRead::epcHex).doesNotContain(C);
        assertThat(r.reportsReceived()).isPositive();
    }

    @Test
    void theLastReportIsShownAsItCame() throws Exception {
        sim.setTags(List.of(SimTag.of(A, 1)));
        LlrpReader r = reader(fast());
        assertThat(r.lastReply()).isEmpty();
        r.connect();
        readUntil(r, m -> m.containsKey(A));
        // the teaching view's first step: the RO_ACCESS_REPORT in LTK's XML, with the EPC's bits
        assertThat(r.lastReply()).get().asString().startsWith("RO_ACCESS_REPORT").containsIgnoringCase(A);
    }

    @Test
    void anEmptyFieldReadsEmpty() throws Exception {
        LlrpReader r = reader(fast());
        r.connect();
        for (int i = 0; i < 5; i++) {
            assertThat(r.read()).isEmpty();
            Thread.sleep(60);
        }
    }

    @Test
    void pollerSeesArrivalsAndDeparturesOnSeveralAntennas() throws Exception {
        LlrpReader r = reader(fast().withAntennas(List.of(1, 2)));
        List<String> events = Collections.synchronizedList(new ArrayList<>());
        TagPoller poller = new TagPoller(r, Duration.ofMillis(100), 3, new TagPoller.Listener() {
            @Override
            public void onArrival(TagRead tag) {
                events.add("arrival " + tag.epcHex() + " " + tag.antenna());
            }

            @Override
            public void onDeparture(TagRead lastSeen) {
                events.add("departure " + lastSeen.epcHex());
            }
        });
        poller.start();
        try {
            await(() -> r.status().state() == ConnectionState.CONNECTED, "connected");
            sim.addTag(SimTag.of(A, 1));
            sim.addTag(SimTag.of(B, 2));
            await(() -> events.contains("arrival " + A + " 1") && events.contains("arrival " + B + " 2"), "two arrivals");
            sim.removeTag(A);
            await(() -> events.contains("departure " + A), "A departs");
            assertThat(events).doesNotContain("departure " + B);
            sim.removeTag(B);
            await(() -> events.contains("departure " + B), "B departs");
        } finally {
            poller.stop();
        }
    }

    @Test
    void answersKeepalives() throws Exception {
        LlrpReader r = reader(fast());
        r.connect();
        await(() -> !sim.connections().isEmpty(), "a connection");
        LlrpSimConnection c = sim.connections().get(0);
        long end = System.nanoTime() + DEADLINE.toNanos();
        while (c.keepaliveAcks() < 3 && System.nanoTime() < end) {
            r.read();
            Thread.sleep(50);
        }
        assertThat(c.keepaliveAcks()).isGreaterThanOrEqualTo(3);
    }

    @Test
    void aSilentReaderIsDroppedAndReconnected() throws Exception {
        sim.setTags(List.of(SimTag.of(A, 1)));
        LlrpReader r = reader(fast());
        r.connect();
        readUntil(r, m -> m.containsKey(A));
        sim.faults().once(SimFault.SILENCE); // keepalives stop too
        long end = System.nanoTime() + DEADLINE.toNanos();
        while (r.status().state() == ConnectionState.CONNECTED && System.nanoTime() < end) {
            try {
                r.read();
            } catch (ReaderException e) {
                assertThat(e.linkLost()).isTrue();
            }
            Thread.sleep(20);
        }
        assertThat(r.status().state()).isEqualTo(ConnectionState.RECONNECTING);
        assertThat(r.status().reason()).contains("no message from");
        sim.faults().clear();
        Map<String, TagRead> seen = readUntil(r, m -> m.containsKey(A) && r.status().state() == ConnectionState.CONNECTED);
        assertThat(seen).containsKey(A);
    }

    @Test
    void theSimulatorKilledAndRestartedOnTheSamePort() throws Exception {
        sim.setTags(List.of(SimTag.of(A, 1)));
        LlrpReader r = reader(fast());
        r.connect();
        readUntil(r, m -> m.containsKey(A));
        sim.close();
        long end = System.nanoTime() + DEADLINE.toNanos();
        while (r.status().state() == ConnectionState.CONNECTED && System.nanoTime() < end) {
            try {
                r.read();
            } catch (ReaderException e) {
                assertThat(e.linkLost()).isTrue();
            }
            Thread.sleep(20);
        }
        assertThat(r.status().state()).isEqualTo(ConnectionState.RECONNECTING);
        for (int i = 0; i < 3; i++) assertThatThrownBy(r::read).isInstanceOf(ReaderException.class);
        sim = new LlrpSimulator();
        server = sim.listenTcp(port);
        sim.setTags(List.of(SimTag.of(B, 1)));
        Map<String, TagRead> seen = readUntil(r, m -> m.containsKey(B));
        assertThat(seen).containsKey(B);
        assertThat(r.status().state()).isEqualTo(ConnectionState.CONNECTED);
    }

    /** Every way of breaking a frame gives one reconnect, and the reads go on. */
    @ParameterizedTest
    @EnumSource(value = SimFault.class, names = {"NON_ASCII", "GARBAGE", "LONG_LINE", "HALF_LINE", "MISSING_OK", "DISCONNECT"})
    void aBrokenFrameDropsTheLinkAndReconnects(SimFault fault) throws Exception {
        sim.setTags(List.of(SimTag.of(A, 1)));
        LlrpReader r = reader(fast());
        r.connect();
        readUntil(r, m -> m.containsKey(A));
        int connectsBefore = count("CONNECTED");
        sim.faults().once(fault);
        readUntil(r, m -> count("RECONNECTING") > 0 && count("CONNECTED") > connectsBefore);
        Map<String, TagRead> seen = readUntil(r, m -> m.containsKey(A));
        assertThat(seen).containsKey(A);
        String lost = states.stream().filter(s -> s.startsWith("RECONNECTING")).findFirst().orElseThrow();
        if (fault != SimFault.DISCONNECT) assertThat(lost).containsAnyOf("malformed", "truncated");
        else assertThat(lost).contains("closed the connection");
    }

    @Test
    void aLostConnectionEventFailsThatAttemptOnly() throws Exception {
        sim.setTags(List.of(SimTag.of(A, 1)));
        sim.faults().once(SimFault.DROP_REPLY); // the first message of a connection is its connection event
        LlrpReader r = reader(fast().withResponseTimeout(Duration.ofMillis(400)));
        assertThatThrownBy(r::connect).isInstanceOf(ReaderException.class).hasMessageContaining("no connection event");
        Map<String, TagRead> seen = readUntil(r, m -> m.containsKey(A));
        assertThat(seen).containsKey(A);
    }

    @Test
    void anErrorStatusDuringSetupFailsThatAttemptOnly() throws Exception {
        sim.setTags(List.of(SimTag.of(A, 1)));
        // message 1 is the connection event (a DELAY of 0 ms leaves it alone), 2 the capabilities response
        sim.faults().delayMs(0).once(SimFault.DELAY).once(SimFault.ERROR_REPLY);
        LlrpReader r = reader(fast());
        assertThatThrownBy(r::connect).isInstanceOf(LlrpStatusException.class)
                .hasMessageContaining("GET_READER_CAPABILITIES failed: R_DeviceError");
        Map<String, TagRead> seen = readUntil(r, m -> m.containsKey(A));
        assertThat(seen).containsKey(A);
        assertThat(states).anyMatch(s -> s.startsWith("RECONNECTING") && s.contains("R_DeviceError"));
    }

    @Test
    void eventsDroppedAndDelayedMessagesKeepTheLink() throws Exception {
        sim.setTags(List.of(SimTag.of(A, 1)));
        LlrpReader r = reader(fast());
        r.connect();
        readUntil(r, m -> m.containsKey(A));
        sim.faults().delayMs(300).once(SimFault.EVENT_INSIDE_REPLY).once(SimFault.DELAY).once(SimFault.DROP_REPLY)
                .once(SimFault.ERROR_REPLY);
        int seenA = 0;
        for (int i = 0; i < 200 && seenA < 10; i++) {
            if (r.read().stream().anyMatch(t -> t.epcHex().equals(A))) seenA++;
            Thread.sleep(30);
        }
        assertThat(seenA).isEqualTo(10);
        assertThat(count("RECONNECTING")).isZero();
    }

    @Test
    void closeDeletesTheRoSpecAndClosesTheConnection() throws Exception {
        LlrpReader r = reader(fast());
        r.connect();
        await(() -> sim.connections().size() == 1, "one connection");
        LlrpSimConnection c = sim.connections().get(0);
        r.close();
        assertThat(c.awaitClosed(10, java.util.concurrent.TimeUnit.SECONDS)).isTrue();
        assertThat(c.closeRequested()).as("CLOSE_CONNECTION received").isTrue();
        assertThat(r.status().state()).isEqualTo(ConnectionState.CLOSED);
        assertThat(states).last().asString().startsWith("CLOSED");
        assertThatThrownBy(r::read).hasMessageContaining("closed");
    }

    @Test
    void aSecondHostIsRefusedWhileTheFirstIsConnected() throws Exception {
        LlrpReader first = reader(fast());
        first.connect();
        LlrpReader second = LlrpReader.tcp("127.0.0.1:" + port, fast().withMaxAttempts(1));
        try {
            assertThatThrownBy(second::connect).hasMessageContaining("refused the connection")
                    .hasMessageContaining("Already_Exists");
            assertThat(second.status().state()).isEqualTo(ConnectionState.FAILED);
        } finally {
            second.close();
        }
    }

    @Test
    void anAntennaTheReaderDoesNotHaveIsAClearError() throws Exception {
        LlrpReader r = reader(fast().withAntennas(List.of(1, 7)).withMaxAttempts(1));
        assertThatThrownBy(r::connect).hasMessageContaining("antenna 7 requested").hasMessageContaining("4 antennas");
    }

    @Test
    void epcsOfAnyHeaderAndLengthArriveAsHex() throws Exception {
        String unknownHeader = "E20000000000000000000001";
        String epc128 = "E280689400005012345678901234ABCD";
        String epc64 = "1122334455667788";
        sim.setTags(List.of(SimTag.of(unknownHeader, 1), SimTag.of(epc128, 1), SimTag.of(epc64, 1)));
        LlrpReader r = reader(fast());
        r.connect();
        Map<String, TagRead> seen = readUntil(r, m -> m.keySet().containsAll(Set.of(unknownHeader, epc128, epc64)));
        assertThat(seen.get(epc128).is96Bit()).isFalse();
        assertThat(seen.get(unknownHeader).is96Bit()).isTrue();
    }

    @Test
    void periodicRoundsReportTheTagsOfTheLastRound() throws Exception {
        sim.setTags(List.of(SimTag.of(A, 1)));
        LlrpReader r = reader(fast().withMode(LlrpReaderConfig.Mode.PERIODIC, Duration.ofMillis(200)));
        r.connect();
        Map<String, TagRead> seen = readUntil(r, m -> m.containsKey(A));
        assertThat(seen).containsKey(A);
        sim.clearTags();
        // after a full round without the tag, reads are empty
        long end = System.nanoTime() + DEADLINE.toNanos();
        Set<TagRead> last = Set.of(new TagRead(A, 1, java.time.Instant.now()));
        while (!last.isEmpty() && System.nanoTime() < end) {
            try {
                last = r.read();
            } catch (ReaderException e) {
                assertThat(e.linkLost()).isFalse();
            }
            Thread.sleep(50);
        }
        assertThat(last).isEmpty();
    }

    private int count(String state) {
        return (int) states.stream().filter(s -> s.startsWith(state + " ") || s.equals(state)).count();
    }
}

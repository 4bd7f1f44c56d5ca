package org.autoid.pose.adapter.reader;

import org.autoid.pose.adapter.reader.sim.BriSimulator;
import org.autoid.pose.adapter.reader.sim.SimFault;
import org.autoid.pose.adapter.reader.sim.SimTag;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.EnumSource;

import java.time.Duration;
import java.util.List;
import java.util.Set;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.stream.Collectors;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

/**
 * The driver against the simulator over one transport; subclasses provide the far end
 * (in-process pipe, TCP on 127.0.0.1, a socat pty pair). Same checks for every transport.
 */
@Timeout(20)
abstract class ReaderTransportContract {
    static final String EPC1 = "3005FB63AC1F3681EC880468";
    static final String EPC2 = "35000000A0000000000004D2";
    static final Duration REPLY_TIMEOUT = Duration.ofMillis(250);

    /** Short, to keep the suite fast; loopback answers in well under a millisecond. */
    Duration replyTimeout() {
        return Duration.ofMillis(150);
    }

    protected BriSimulator sim;
    protected BriReader reader;
    protected final List<ConnectionStatus> statuses = new CopyOnWriteArrayList<>();
    protected final List<TagRead> events = new CopyOnWriteArrayList<>();

    /** Starts the far end serving {@link #sim}. */
    abstract void startFarEnd() throws Exception;

    abstract BriLink.Opener opener();

    /** The reader vanishes (process killed, cable pulled). */
    abstract void killFarEnd() throws Exception;

    /** Called after the simulator dropped the connection itself; pty needs a new socat. */
    void afterSimDisconnect() throws Exception {}

    static BriReaderConfig testConfig() {
        return testConfig(REPLY_TIMEOUT);
    }

    static BriReaderConfig testConfig(Duration replyTimeout) {
        return BriReaderConfig.defaults().withAntennas(List.of(1, 2)).withReplyTimeout(replyTimeout)
                .withBackoff(Duration.ofMillis(50), Duration.ofMillis(200));
    }

    @BeforeEach
    void setUp() throws Exception {
        sim = new BriSimulator();
        sim.setTags(List.of(SimTag.of(EPC1, 1)));
        startFarEnd();
        reader = new BriReader(opener(), testConfig(replyTimeout()), "test reader");
        reader.addConnectionListener(statuses::add);
        reader.addTagListener(events::add);
    }

    @AfterEach
    void tearDown() throws Exception {
        if (reader != null) reader.close();
        if (sim != null) sim.close();
        killFarEnd();
    }

    static Set<String> epcs(Set<TagRead> reads) {
        return reads.stream().map(TagRead::epcHex).collect(Collectors.toSet());
    }

    /** Reads until it succeeds or the deadline passes (reconnect with back-off in between). */
    Set<TagRead> readEventually(Duration within) throws Exception {
        long deadline = System.nanoTime() + within.toNanos();
        ReaderException last = null;
        while (System.nanoTime() < deadline) {
            try {
                return reader.read();
            } catch (ReaderException e) {
                last = e;
                Thread.sleep(20);
            }
        }
        throw new AssertionError("no successful read within " + within, last);
    }

    @Test
    void readsTagsWithTheirAntennaAndConfiguresTheReader() throws Exception {
        sim.setTags(List.of(SimTag.of(EPC1, 1), SimTag.of(EPC2, 2), SimTag.of("300000000000000000000099", 3)));
        Set<TagRead> reads = reader.read();
        assertThat(reads).extracting(TagRead::epcHex, TagRead::antenna)
                .containsExactlyInAnyOrder(org.assertj.core.groups.Tuple.tuple(EPC1, 1), org.assertj.core.groups.Tuple.tuple(EPC2, 2));
        assertThat(reader.status().state()).isEqualTo(ConnectionState.CONNECTED);
        assertThat(reader.version()).contains("IM5 RFID Reader Ver 9.11", "Basic Reader Interface Version 3.01");
        assertThat(reader.execute("ATTRIB NOTAGRPT").texts()).containsExactly("NOTAGRPT=ON");
        assertThat(reader.execute("ATTRIB TAGTYPE").texts()).containsExactly("TAGTYPE=EPCC1G2");
        assertThat(reader.execute("ATTRIB ANTS").texts()).containsExactly("ANTS=1,2");
    }

    @Test
    void emptyFieldReadsAsNoTags() throws Exception {
        sim.clearTags();
        assertThat(reader.read()).isEmpty();
        sim.addTag(SimTag.of(EPC2, 2));
        assertThat(epcs(reader.read())).containsExactly(EPC2);
    }

    @Test
    void errorRepliesAreReportedAndTheLinkStays() throws Exception {
        assertThatThrownBy(() -> reader.execute("ATTRIB FOO=1"))
                .isInstanceOfSatisfying(BriErrorException.class, e -> assertThat(e.code()).isEqualTo("ERR"));
        reader.execute("ATTRIB ANTTRIES=5");
        assertThat(reader.execute("ATTRIB ANTTRIES").texts()).containsExactly("ANTTRIES=5");
        sim.faults().once(SimFault.ERROR_REPLY);
        assertThatThrownBy(() -> reader.read())
                .isInstanceOfSatisfying(BriErrorException.class, e -> assertThat(e.code()).isEqualTo("RDERR"));
        assertThat(epcs(reader.read())).containsExactly(EPC1);
    }

    @Test
    void eventReportsBetweenRepliesGoToTheListener() throws Exception {
        reader.read();
        reader.execute("READ ANT,EPCID REPORT=EVENT");
        sim.addTag(SimTag.of(EPC2, 2));
        long deadline = System.nanoTime() + Duration.ofSeconds(3).toNanos();
        while (events.stream().noneMatch(t -> t.epcHex().equals(EPC2)) && System.nanoTime() < deadline) {
            reader.listen(Duration.ofMillis(50));
        }
        assertThat(events).extracting(TagRead::epcHex).contains(EPC1, EPC2);
        assertThat(events).filteredOn(t -> t.epcHex().equals(EPC2)).extracting(TagRead::antenna).contains(2);
        // other events are logged, not mistaken for replies
        sim.emitEvent("EVT:TRIGGER dock GPIO 1");
        Thread.sleep(60);
        assertThat(epcs(reader.read())).containsExactlyInAnyOrder(EPC1, EPC2);
        reader.execute("READ STOP");
    }

    @Test
    void anEventInsideAReplyIsDispatchedAndNotPartOfTheReply() throws Exception {
        sim.setTags(List.of(SimTag.of(EPC1, 1), SimTag.of(EPC2, 1)));
        reader.read();
        sim.faults().once(SimFault.EVENT_INSIDE_REPLY);
        assertThat(epcs(reader.read())).containsExactlyInAnyOrder(EPC1, EPC2);
        assertThat(events).extracting(TagRead::epcHex).containsExactly(EPC1);
    }

    @ParameterizedTest
    @EnumSource(value = SimFault.class, names = {"GARBAGE", "LONG_LINE", "NON_ASCII", "HALF_LINE", "MISSING_OK", "DROP_REPLY"})
    void aBrokenReplyIsDiscardedAndTheNextReadWorks(SimFault fault) throws Exception {
        assertThat(epcs(reader.read())).containsExactly(EPC1);
        sim.faults().once(fault);
        long t0 = System.nanoTime();
        assertThatThrownBy(() -> reader.read())
                .isInstanceOfSatisfying(BriProtocolException.class, e -> assertThat(e.linkLost()).isFalse());
        assertThat(Duration.ofNanos(System.nanoTime() - t0)).isLessThan(replyTimeout().multipliedBy(4));
        for (int i = 0; i < 3; i++) assertThat(epcs(reader.read())).containsExactly(EPC1);
        assertThat(reader.status().state()).isEqualTo(ConnectionState.CONNECTED);
    }

    @Test
    void aSlowReplyWithinTheTimeoutIsFine() throws Exception {
        reader.read();
        sim.faults().delayMs(replyTimeout().toMillis() / 3).once(SimFault.DELAY);
        assertThat(epcs(reader.read())).containsExactly(EPC1);
    }

    @Test
    void aReplyLaterThanTheTimeoutIsDiscardedAndDoesNotPoisonTheNext() throws Exception {
        reader.read();
        sim.setTags(List.of(SimTag.of(EPC2, 1)));
        sim.faults().delayMs(replyTimeout().toMillis() + 150).once(SimFault.DELAY);
        assertThatThrownBy(() -> reader.read()).isInstanceOf(BriProtocolException.class);
        sim.setTags(List.of(SimTag.of(EPC1, 1)));
        for (int i = 0; i < 3; i++) assertThat(epcs(reader.read())).containsExactly(EPC1);
        assertThat(reader.execute("ATTRIB ANTS").texts()).containsExactly("ANTS=1,2");
    }

    @Test
    void aSilentReaderIsDroppedAndReconnectedWhenItAnswersAgain() throws Exception {
        reader.read();
        sim.faults().once(SimFault.SILENCE);
        assertThatThrownBy(() -> reader.read())
                .isInstanceOfSatisfying(ReaderException.class, e -> assertThat(e.linkLost()).isTrue());
        assertThat(reader.status().state()).isEqualTo(ConnectionState.RECONNECTING);
        sim.faults().clear();
        assertThat(epcs(readEventually(Duration.ofSeconds(5)))).containsExactly(EPC1);
        assertThat(reader.status().state()).isEqualTo(ConnectionState.CONNECTED);
    }

    @Test
    void aDroppedConnectionIsReconnected() throws Exception {
        reader.read();
        sim.faults().once(SimFault.DISCONNECT);
        assertThatThrownBy(() -> reader.read())
                .isInstanceOfSatisfying(ReaderException.class, e -> assertThat(e.linkLost()).isTrue());
        afterSimDisconnect();
        assertThat(epcs(readEventually(Duration.ofSeconds(5)))).containsExactly(EPC1);
        assertThat(statuses).extracting(ConnectionStatus::state)
                .containsSubsequence(ConnectionState.CONNECTED, ConnectionState.RECONNECTING, ConnectionState.CONNECTED);
    }

    @Test
    void reconnectsAfterTheReaderIsKilledAndRestarted() throws Exception {
        assertThat(epcs(reader.read())).containsExactly(EPC1);
        killFarEnd();
        assertThatThrownBy(() -> reader.read()).isInstanceOf(ReaderException.class);
        // while it is gone, reads fail fast or after one timeout, never hang
        for (int i = 0; i < 3; i++) {
            long t0 = System.nanoTime();
            assertThatThrownBy(() -> reader.read()).isInstanceOf(ReaderException.class);
            assertThat(Duration.ofNanos(System.nanoTime() - t0)).isLessThan(replyTimeout().multipliedBy(5));
        }
        assertThat(reader.status().state()).isEqualTo(ConnectionState.RECONNECTING);
        startFarEnd();
        assertThat(epcs(readEventually(Duration.ofSeconds(5)))).containsExactly(EPC1);
        assertThat(statuses).extracting(ConnectionStatus::state)
                .containsSubsequence(ConnectionState.CONNECTED, ConnectionState.RECONNECTING, ConnectionState.CONNECTED);
    }

    @Test
    void givesUpAfterMaxAttemptsWhenConfigured() throws Exception {
        reader.close();
        killFarEnd();
        reader = new BriReader(opener(), testConfig(replyTimeout()).withMaxAttempts(2).withBackoff(Duration.ofMillis(10), Duration.ofMillis(10)), "t");
        reader.addConnectionListener(statuses::add);
        assertThatThrownBy(() -> reader.read()).isInstanceOf(ReaderException.class);
        Thread.sleep(20);
        assertThatThrownBy(() -> reader.read()).isInstanceOf(ReaderException.class);
        assertThat(reader.status().state()).isEqualTo(ConnectionState.FAILED);
        assertThat(reader.status().reason()).isNotBlank();
        startFarEnd();
        reader.connect();
        assertThat(epcs(reader.read())).containsExactly(EPC1);
    }
}

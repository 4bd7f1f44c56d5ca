package org.autoid.pose.adapter.reader.llrp;

import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.Combinators;
import net.jqwik.api.Example;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;
import net.jqwik.api.constraints.IntRange;
import net.jqwik.api.constraints.Size;
import net.jqwik.api.lifecycle.AfterContainer;
import net.jqwik.api.lifecycle.BeforeContainer;
import org.autoid.pose.adapter.reader.ConnectionState;
import org.autoid.pose.adapter.reader.ReaderException;
import org.autoid.pose.adapter.reader.TagPoller;
import org.autoid.pose.adapter.reader.TagRead;
import org.autoid.pose.adapter.reader.sim.SimTag;
import org.autoid.pose.adapter.reader.sim.llrp.LlrpSimConnection;
import org.autoid.pose.adapter.reader.sim.llrp.LlrpSimulator;
import org.llrp.ltk.generated.messages.KEEPALIVE;
import org.llrp.ltk.generated.messages.RO_ACCESS_REPORT;
import org.llrp.ltk.generated.parameters.AntennaID;
import org.llrp.ltk.generated.parameters.EPC_96;
import org.llrp.ltk.generated.parameters.TagReportData;
import org.llrp.ltk.types.Integer96_HEX;
import org.llrp.ltk.types.LLRPMessage;
import org.llrp.ltk.types.UnsignedInteger;
import org.llrp.ltk.types.UnsignedShort;

import java.io.ByteArrayOutputStream;
import java.time.Duration;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.Collections;
import java.util.List;
import java.util.concurrent.atomic.AtomicInteger;

import static org.assertj.core.api.Assertions.assertThat;

/**
 * Hostile bytes: the framer alone (pure), then through the real driver over loopback TCP (the
 * simulator sets the connection up, then slips random bytes, truncated frames and oversized
 * length fields between its messages). Nothing may hang a read or kill the poller.
 */
class LlrpFuzzTest {
    static final String A = "3005FB63AC1F3681EC880468";
    /** A read may wait for one response timeout (a truncated frame) plus its drain; more is a hang. */
    static final Duration RESPONSE_TIMEOUT = Duration.ofMillis(800);
    static final long READ_BOUND_MS = RESPONSE_TIMEOUT.toMillis() + 5000;

    static LlrpSimulator sim;
    static LlrpReader reader;
    static final AtomicInteger connects = new AtomicInteger();

    @BeforeContainer
    static void startSimulatorAndReader() throws Exception {
        sim = new LlrpSimulator();
        int port = sim.listenTcp(0).port();
        sim.setTags(List.of(SimTag.of(A, 1)));
        reader = LlrpReader.tcp("127.0.0.1:" + port, LlrpReaderConfig.defaults().withResponseTimeout(RESPONSE_TIMEOUT)
                .withKeepalive(Duration.ofMillis(100), Duration.ofMillis(1500))
                .withBackoff(Duration.ofMillis(10), Duration.ofMillis(100)));
        reader.addConnectionListener(s -> {
            if (s.state() == ConnectionState.CONNECTED) connects.incrementAndGet();
        });
    }

    @AfterContainer
    static void stop() {
        if (reader != null) reader.close();
        if (sim != null) sim.close();
    }

    // ---- the framer alone ----

    @Property(tries = 500)
    void randomBytesOnlyEverGiveFramesOrAProtocolError(@ForAll @Size(max = 3000) byte[] bytes,
                                                       @ForAll @IntRange(min = 1, max = 700) int chunk) {
        LlrpFramer framer = new LlrpFramer(1024);
        try {
            for (int i = 0; i < bytes.length; i += chunk) {
                framer.feed(bytes, i, Math.min(chunk, bytes.length - i));
                for (byte[] f; (f = framer.next()) != null; ) {
                    assertThat((long) f.length).isEqualTo(LlrpFramer.lengthField(f));
                    assertThat(f.length).isBetween(LlrpFramer.HEADER_BYTES, 1024);
                }
                assertThat(framer.buffered()).isLessThanOrEqualTo(1024 + chunk);
            }
        } catch (LlrpProtocolException e) {
            assertThat(e.linkLost()).isTrue();
            assertThat(e.getMessage()).startsWith("malformed LLRP frame");
        }
    }

    @Property(tries = 300)
    void validFramesInAnyChunkingComeOutWhole(@ForAll @IntRange(min = 1, max = 40) int count,
                                              @ForAll @IntRange(min = 1, max = 97) int chunk) throws Exception {
        List<byte[]> sent = new ArrayList<>();
        ByteArrayOutputStream stream = new ByteArrayOutputStream();
        for (int i = 0; i < count; i++) {
            byte[] f = (i % 3 == 0 ? keepalive(i) : report(i)).encodeBinary();
            sent.add(f);
            stream.writeBytes(f);
        }
        byte[] bytes = stream.toByteArray();
        LlrpFramer framer = new LlrpFramer();
        List<byte[]> got = new ArrayList<>();
        for (int i = 0; i < bytes.length; i += chunk) {
            framer.feed(bytes, i, Math.min(chunk, bytes.length - i));
            for (byte[] f; (f = framer.next()) != null; ) got.add(f);
        }
        assertThat(got).hasSize(sent.size());
        for (int i = 0; i < got.size(); i++) assertThat(got.get(i)).isEqualTo(sent.get(i));
        assertThat(framer.hasPartial()).isFalse();
    }

    // ---- through the driver ----

    @Property(tries = 40)
    void hostileBytesNeverHangAReadAndTheReaderComesBack(@ForAll("hostile") byte[] bytes) throws Exception {
        LlrpSimConnection c = connected();
        c.inject(bytes);
        long end = System.nanoTime() + Duration.ofSeconds(30).toNanos();
        int fresh = 0;
        // a few reads after the bytes went out, then the tag must be read again on a live link
        while (fresh < 3 && System.nanoTime() < end) {
            long t0 = System.nanoTime();
            try {
                if (reader.read().stream().anyMatch(t -> t.epcHex().equals(A))) fresh++;
            } catch (ReaderException e) {
                assertThat(e.getMessage()).isNotBlank();
            }
            long ms = (System.nanoTime() - t0) / 1_000_000;
            assertThat(ms).as("one read() took %d ms", ms).isLessThan(READ_BOUND_MS);
            Thread.sleep(10);
        }
        assertThat(fresh).as("reads of the tag after the hostile bytes").isEqualTo(3);
    }

    @Example
    void thePollerSurvivesAStormOfHostileFrames() throws Exception {
        List<String> events = Collections.synchronizedList(new ArrayList<>());
        TagPoller poller = new TagPoller(reader, Duration.ofMillis(50), 3, new TagPoller.Listener() {
            @Override
            public void onArrival(TagRead tag) {
                events.add("arrival " + tag.epcHex());
            }

            @Override
            public void onDeparture(TagRead lastSeen) {
                events.add("departure " + lastSeen.epcHex());
            }
        });
        int before = connects.get();
        poller.start();
        try {
            java.util.Random random = new java.util.Random(15);
            for (int i = 0; i < 10; i++) {
                connected().inject(hostileSample(random));
                Thread.sleep(100);
            }
            waitFor(() -> connects.get() > before, "a reconnect");
            String b = "35000000A0000000000004D2";
            sim.addTag(SimTag.of(b, 1));
            waitFor(() -> events.contains("arrival " + b), "B arrives after the storm");
            sim.removeTag(b);
            waitFor(() -> events.contains("departure " + b), "B departs after the storm");
        } finally {
            poller.stop();
            sim.removeTag("35000000A0000000000004D2");
        }
    }

    @Provide
    Arbitrary<byte[]> hostile() {
        Arbitrary<byte[]> random = Arbitraries.bytes().array(byte[].class).ofMinSize(1).ofMaxSize(600);
        Arbitrary<byte[]> truncated = Arbitraries.integers().between(1, 60).map(cut -> {
            byte[] f = encode(report(cut));
            return Arrays.copyOf(f, Math.min(cut, f.length - 1));
        });
        Arbitrary<byte[]> oversized = Arbitraries.longs().between(LlrpFramer.DEFAULT_MAX_FRAME + 1L, 0xFFFFFFFFL).map(len -> {
            byte[] f = encode(report(1));
            f[2] = (byte) (len >>> 24);
            f[3] = (byte) (len >>> 16);
            f[4] = (byte) (len >>> 8);
            f[5] = (byte) (len >>> 0);
            return f;
        });
        Arbitrary<byte[]> undersized = Arbitraries.integers().between(0, 9).map(len -> {
            byte[] f = encode(report(2));
            f[2] = 0;
            f[3] = 0;
            f[4] = 0;
            f[5] = (byte) (int) len;
            return f;
        });
        Arbitrary<byte[]> randomBody = Combinators.combine(Arbitraries.integers().between(0, 1023),
                Arbitraries.bytes().array(byte[].class).ofMaxSize(300)).as((type, body) -> {
            byte[] f = new byte[10 + body.length];
            f[0] = (byte) ((1 << 2) | (type >>> 8));
            f[1] = (byte) (int) type;
            int len = f.length;
            f[2] = (byte) (len >>> 24);
            f[3] = (byte) (len >>> 16);
            f[4] = (byte) (len >>> 8);
            f[5] = (byte) len;
            System.arraycopy(body, 0, f, 10, body.length);
            return f;
        });
        return Arbitraries.oneOf(random, truncated, oversized, undersized, randomBody);
    }

    private static byte[] hostileSample(java.util.Random r) {
        byte[] f = encode(report(r.nextInt(100)));
        return switch (r.nextInt(3)) {
            case 0 -> Arrays.copyOf(f, 1 + r.nextInt(f.length - 1));
            case 1 -> {
                f[2] = (byte) 0xFF;
                yield f;
            }
            default -> {
                byte[] g = new byte[1 + r.nextInt(200)];
                r.nextBytes(g);
                yield g;
            }
        };
    }

    /** Waits until the reader is connected and returns the simulator's side of the connection. */
    private static LlrpSimConnection connected() throws Exception {
        long end = System.nanoTime() + Duration.ofSeconds(30).toNanos();
        while (System.nanoTime() < end) {
            try {
                reader.read();
            } catch (ReaderException e) {
                // reconnecting
            }
            List<LlrpSimConnection> cs = sim.connections();
            if (reader.status().state() == ConnectionState.CONNECTED && cs.size() == 1 && cs.get(0).isOpen()) return cs.get(0);
            Thread.sleep(10);
        }
        throw new AssertionError("reader not connected: " + reader.status());
    }

    private static void waitFor(java.util.function.BooleanSupplier c, String what) throws InterruptedException {
        long end = System.nanoTime() + Duration.ofSeconds(30).toNanos();
        while (!c.getAsBoolean()) {
            if (System.nanoTime() > end) throw new AssertionError("timed out waiting for " + what);
            Thread.sleep(10);
        }
    }

    static RO_ACCESS_REPORT report(int i) {
        RO_ACCESS_REPORT r = new RO_ACCESS_REPORT();
        TagReportData d = new TagReportData();
        EPC_96 e = new EPC_96();
        e.setEPC(new Integer96_HEX(String.format("30%022X", i), 16));
        d.setEPCParameter(e);
        AntennaID a = new AntennaID();
        a.setAntennaID(new UnsignedShort(1 + i % 4));
        d.setAntennaID(a);
        r.addToTagReportDataList(d);
        r.setMessageID(new UnsignedInteger(i));
        return r;
    }

    static KEEPALIVE keepalive(int i) {
        KEEPALIVE k = new KEEPALIVE();
        k.setMessageID(new UnsignedInteger(i));
        return k;
    }

    static byte[] encode(LLRPMessage m) {
        try {
            return m.encodeBinary();
        } catch (Exception e) {
            throw new IllegalStateException(e);
        }
    }
}

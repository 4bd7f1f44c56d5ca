package org.autoid.pose.adapter.reader.sim.llrp;

import org.autoid.pose.adapter.reader.BriLink;
import org.autoid.pose.adapter.reader.llrp.LlrpReader;
import org.autoid.pose.adapter.reader.llrp.LlrpReaderConfig;
import org.autoid.pose.adapter.reader.sim.FaultPlan;
import org.autoid.pose.adapter.reader.sim.HostConnection;
import org.autoid.pose.adapter.reader.sim.ReaderSimulator;
import org.autoid.pose.adapter.reader.sim.TagField;
import org.autoid.pose.adapter.reader.sim.TagScript;

/**
 * A simulated LLRP 1.0.1 reader speaking the LLRP Toolkit's message classes over TCP (5084 on
 * real readers) or an in-process pipe: the same tag field, tags files and fault plan as the BRI
 * simulator ({@link TagField}, {@link TagScript}, {@link FaultPlan}); four antennas; one
 * inventory round every {@code roundMs}. Like a real reader it serves one host at a time: a
 * second connection gets a {@code ConnectionAttemptEvent} of
 * {@code Failed_A_Client_Initiated_Connection_Already_Exists} and is closed.
 *
 * <pre>
 * LlrpSimulator sim = new LlrpSimulator();
 * sim.setTags(List.of(SimTag.of("3005FB63AC1F3681EC880468", 2)));
 * int port = sim.listenTcp(0).port();
 * LlrpReader reader = LlrpReader.tcp("127.0.0.1:" + port, LlrpReaderConfig.defaults().withAntennas(List.of(1, 2)));
 * </pre>
 */
public final class LlrpSimulator extends ReaderSimulator<LlrpSimConnection> {
    /** Firmware string the simulator reports; its PEN 0 is "reserved", so no real maker is claimed. */
    public static final String FIRMWARE = "pose station LLRP simulator 1.0";

    private final int antennaCount;
    private final long roundMs;
    private LlrpSimConnection active;

    public LlrpSimulator() {
        this(4, 50);
    }

    public LlrpSimulator(int antennaCount, long roundMs) {
        this(new TagField(), antennaCount, roundMs);
    }

    /** Reads an existing field (e.g. the one the simulated station moves its box through). */
    public LlrpSimulator(TagField field, int antennaCount, long roundMs) {
        super(field, "llrp-sim", "LLRP simulator");
        if (antennaCount < 1 || antennaCount > 8) throw new IllegalArgumentException("antennas 1..8");
        if (roundMs < 1) throw new IllegalArgumentException("roundMs >= 1");
        this.antennaCount = antennaCount;
        this.roundMs = roundMs;
    }

    @Override
    protected LlrpSimConnection newConnection(BriLink link) {
        return new LlrpSimConnection(this, link);
    }

    int antennaCount() {
        return antennaCount;
    }

    long roundMs() {
        return roundMs;
    }

    LlrpSimSession.Identity identity() {
        return new LlrpSimSession.Identity(0, 1, FIRMWARE);
    }

    long wallMicros() {
        java.time.Instant now = java.time.Instant.now();
        return now.getEpochSecond() * 1_000_000L + now.getNano() / 1000;
    }

    /** A reader wired to this simulator in process; every (re)connect opens a fresh pipe. */
    public LlrpReader newInProcessReader(LlrpReaderConfig config) {
        return new LlrpReader(this::connectInProcess, config, "in-process LLRP simulator");
    }

    synchronized boolean claim(LlrpSimConnection c) {
        if (active != null && active.isOpen() && active != c) return false;
        active = c;
        return true;
    }

    @Override
    protected synchronized void connectionEnded(HostConnection c) {
        super.connectionEnded(c);
        if (active == c) active = null;
    }
}

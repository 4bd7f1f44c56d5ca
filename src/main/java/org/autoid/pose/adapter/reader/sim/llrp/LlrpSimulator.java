package org.autoid.pose.adapter.reader.sim.llrp;

import org.autoid.pose.adapter.reader.BriLink;
import org.autoid.pose.adapter.reader.PipedLink;
import org.autoid.pose.adapter.reader.TcpLink;
import org.autoid.pose.adapter.reader.llrp.LlrpReader;
import org.autoid.pose.adapter.reader.llrp.LlrpReaderConfig;
import org.autoid.pose.adapter.reader.sim.FaultPlan;
import org.autoid.pose.adapter.reader.sim.SimTag;
import org.autoid.pose.adapter.reader.sim.TagField;
import org.autoid.pose.adapter.reader.sim.TagScript;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

import java.io.IOException;
import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.net.ServerSocket;
import java.net.Socket;
import java.nio.file.Path;
import java.util.Collection;
import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;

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
public final class LlrpSimulator implements AutoCloseable {
    private static final Logger log = LoggerFactory.getLogger(LlrpSimulator.class);
    /** Firmware string the simulator reports; its PEN 0 is "reserved", so no real maker is claimed. */
    public static final String FIRMWARE = "pose station LLRP simulator 1.0";

    private final TagField field;
    private final FaultPlan faults = new FaultPlan();
    private final List<LlrpSimConnection> connections = new CopyOnWriteArrayList<>();
    private final List<Server> servers = new CopyOnWriteArrayList<>();
    private final long startNanos = System.nanoTime();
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
        this.field = field;
        if (antennaCount < 1 || antennaCount > 8) throw new IllegalArgumentException("antennas 1..8");
        if (roundMs < 1) throw new IllegalArgumentException("roundMs >= 1");
        this.antennaCount = antennaCount;
        this.roundMs = roundMs;
    }

    public TagField field() {
        return field;
    }

    public void setTags(Collection<SimTag> tags) {
        field.setTags(tags);
    }

    public void addTag(SimTag tag) {
        field.add(tag);
    }

    public void removeTag(String epcHex) {
        field.remove(epcHex);
    }

    public void clearTags() {
        field.setTags(List.of());
    }

    public void loadScript(Path file) throws IOException {
        field.setTags(TagScript.load(file));
    }

    public FaultPlan faults() {
        return faults;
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

    /** Milliseconds since the simulator started (the clock of tag scripts). */
    public long nowMs() {
        return (System.nanoTime() - startNanos) / 1_000_000L;
    }

    long wallMicros() {
        java.time.Instant now = java.time.Instant.now();
        return now.getEpochSecond() * 1_000_000L + now.getNano() / 1000;
    }

    /** Serves one host on {@code link} until either side closes it. */
    public LlrpSimConnection serve(BriLink link) {
        LlrpSimConnection c = new LlrpSimConnection(this, link);
        connections.add(c);
        c.start();
        return c;
    }

    /** A new in-process connection; returns the host's end. */
    public BriLink connectInProcess() {
        PipedLink[] pair = PipedLink.pair("llrp-sim");
        serve(pair[1]);
        return pair[0];
    }

    /** A reader wired to this simulator in process; every (re)connect opens a fresh pipe. */
    public LlrpReader newInProcessReader(LlrpReaderConfig config) {
        return new LlrpReader(this::connectInProcess, config, "in-process LLRP simulator");
    }

    /** Listens on 127.0.0.1; port 0 picks a free port. */
    public Server listenTcp(int port) throws IOException {
        return listenTcp(InetAddress.getLoopbackAddress(), port);
    }

    public Server listenTcp(InetAddress bind, int port) throws IOException {
        Server s = new Server(bind, port);
        servers.add(s);
        return s;
    }

    public List<LlrpSimConnection> connections() {
        return List.copyOf(connections);
    }

    /** Drops every host connection (the simulator keeps listening). */
    public void disconnectAll() {
        for (LlrpSimConnection c : connections) c.close();
    }

    synchronized boolean claim(LlrpSimConnection c) {
        if (active != null && active.isOpen() && active != c) return false;
        active = c;
        return true;
    }

    synchronized void connectionEnded(LlrpSimConnection c) {
        connections.remove(c);
        if (active == c) active = null;
    }

    /** Stops listening and drops every connection. */
    @Override
    public void close() {
        for (Server s : servers) s.close();
        servers.clear();
        disconnectAll();
    }

    /** The TCP front end. */
    public final class Server implements AutoCloseable {
        private final ServerSocket server;
        private final Thread acceptor;

        private Server(InetAddress bind, int port) throws IOException {
            server = new ServerSocket();
            server.setReuseAddress(true);
            server.bind(new InetSocketAddress(bind, port));
            acceptor = new Thread(this::acceptLoop, "llrp-sim tcp " + port());
            acceptor.setDaemon(true);
            acceptor.start();
            log.info("LLRP simulator listening on {}:{}", bind.getHostAddress(), port());
        }

        public int port() {
            return server.getLocalPort();
        }

        private void acceptLoop() {
            while (!server.isClosed()) {
                try {
                    Socket s = server.accept();
                    serve(new TcpLink(s));
                } catch (IOException e) {
                    if (!server.isClosed()) log.warn("LLRP simulator accept failed: {}", e.getMessage());
                }
            }
        }

        /** Stops listening; connections already made stay until the simulator closes them. */
        @Override
        public void close() {
            try {
                server.close();
            } catch (IOException ignored) {
                // closing anyway
            }
            try {
                acceptor.join(2000);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            }
        }
    }
}

package org.autoid.pose.adapter.reader.sim;

import org.autoid.pose.adapter.reader.BriLink;
import org.autoid.pose.adapter.reader.BriReader;
import org.autoid.pose.adapter.reader.BriReaderConfig;
import org.autoid.pose.adapter.reader.PipedLink;
import org.autoid.pose.adapter.reader.SerialLink;

import java.io.IOException;
import java.net.InetAddress;
import java.nio.file.Path;
import java.util.Collection;
import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;

/**
 * A simulated Intermec BRI reader: a field of tags (scripted or changed live), a fault plan,
 * and any number of host connections over a pty, TCP, or an in-process pipe. Each connection
 * has its own attributes, as on a real reader; the field and faults are shared.
 *
 * <pre>
 * BriSimulator sim = new BriSimulator();
 * sim.setTags(List.of(SimTag.of("3005FB63AC1F3681EC880468")));
 * BriReader reader = sim.newInProcessReader(BriReaderConfig.defaults());
 * </pre>
 */
public final class BriSimulator implements AutoCloseable {
    private final TagField field = new TagField();
    private final FaultPlan faults = new FaultPlan();
    private final List<String> version;
    private final List<SimConnection> connections = new CopyOnWriteArrayList<>();
    private final List<SimTcpServer> servers = new CopyOnWriteArrayList<>();
    private final long startNanos = System.nanoTime();

    public BriSimulator() {
        this(BriCommandInterpreter.DEFAULT_VERSION);
    }

    public BriSimulator(List<String> version) {
        this.version = List.copyOf(version);
    }

    public TagField field() {
        return field;
    }

    /** Replaces the tags in the field (the station/GUI moves a box in or out with this). */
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

    /** Loads a tags file (see {@link TagScript}) into the field, replacing it. */
    public void loadScript(Path file) throws IOException {
        field.setTags(TagScript.load(file));
    }

    public FaultPlan faults() {
        return faults;
    }

    List<String> version() {
        return version;
    }

    /** Milliseconds since the simulator started (the clock of tag scripts). */
    public long nowMs() {
        return (System.nanoTime() - startNanos) / 1_000_000L;
    }

    /** Sends an asynchronous line (e.g. {@code EVT:TRIGGER dock GPIO 1}) to every connected host. */
    public void emitEvent(String line) {
        for (SimConnection c : connections) c.queueEvent(line);
    }

    /** Serves one host on {@code link} until either side closes it. */
    public SimConnection serve(BriLink link) {
        SimConnection c = new SimConnection(this, link);
        connections.add(c);
        c.start();
        return c;
    }

    /** Opens the simulator's end of a serial line (e.g. one end of a socat pty pair) and serves it. */
    public SimConnection serveSerial(String portName) throws IOException {
        return serve(SerialLink.open(portName, SerialLink.DEFAULT_BAUD));
    }

    /** A new in-process connection; returns the host's end. */
    public BriLink connectInProcess() {
        PipedLink[] pair = PipedLink.pair("bri-sim");
        serve(pair[1]);
        return pair[0];
    }

    /** A reader wired to this simulator in process (no serial port, no socket); reconnects make new pipes. */
    public BriReader newInProcessReader(BriReaderConfig config) {
        return new BriReader(this::connectInProcess, config, "in-process simulator");
    }

    /** Listens on 127.0.0.1; port 0 picks a free port ({@link SimTcpServer#port()}). */
    public SimTcpServer listenTcp(int port) throws IOException {
        return listenTcp(InetAddress.getLoopbackAddress(), port);
    }

    public SimTcpServer listenTcp(InetAddress bind, int port) throws IOException {
        SimTcpServer s = new SimTcpServer(this, bind, port);
        servers.add(s);
        return s;
    }

    public List<SimConnection> connections() {
        return List.copyOf(connections);
    }

    /** Drops every host connection (the simulator keeps listening). */
    public void disconnectAll() {
        for (SimConnection c : connections) c.close();
    }

    void connectionEnded(SimConnection c) {
        connections.remove(c);
    }

    @Override
    public void close() {
        for (SimTcpServer s : servers) s.close();
        servers.clear();
        disconnectAll();
    }
}

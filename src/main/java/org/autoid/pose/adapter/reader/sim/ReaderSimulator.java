package org.autoid.pose.adapter.reader.sim;

import org.autoid.pose.adapter.reader.BriLink;
import org.autoid.pose.adapter.reader.PipedLink;

import java.io.IOException;
import java.net.InetAddress;
import java.nio.file.Path;
import java.util.Collection;
import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;

/**
 * What every simulated reader has, whatever it speaks: the field of tags (shared by its
 * connections, changed live), the {@link FaultPlan}, the clock of tag scripts, and its front
 * ends (TCP servers, in-process pipes) with the host connections they make. The protocol is
 * the subclass's: {@link BriSimulator}, {@code sim.llrp.LlrpSimulator}.
 *
 * @param <C> the protocol's connection
 */
public abstract class ReaderSimulator<C extends HostConnection> implements AutoCloseable {
    private final TagField field;
    private final FaultPlan faults = new FaultPlan();
    private final String threadPrefix;
    private final String label;
    private final List<C> connections = new CopyOnWriteArrayList<>();
    private final List<SimTcpServer> servers = new CopyOnWriteArrayList<>();
    private final long startNanos = System.nanoTime();

    /**
     * @param threadPrefix names its threads and pipes ({@code bri-sim})
     * @param label        names it in log lines ({@code simulator})
     */
    protected ReaderSimulator(TagField field, String threadPrefix, String label) {
        this.field = field;
        this.threadPrefix = threadPrefix;
        this.label = label;
    }

    /** The protocol's connection for one host (not started yet). */
    protected abstract C newConnection(BriLink link);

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

    /** Milliseconds since the simulator started (the clock of tag scripts). */
    public long nowMs() {
        return (System.nanoTime() - startNanos) / 1_000_000L;
    }

    /** Serves one host on {@code link} until either side closes it. */
    public C serve(BriLink link) {
        C c = newConnection(link);
        connections.add(c);
        c.start();
        return c;
    }

    /** A new in-process connection; returns the host's end. */
    public BriLink connectInProcess() {
        PipedLink[] pair = PipedLink.pair(threadPrefix);
        serve(pair[1]);
        return pair[0];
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

    public List<C> connections() {
        return List.copyOf(connections);
    }

    /** Drops every host connection (the simulator keeps listening). */
    public void disconnectAll() {
        for (C c : connections) c.close();
    }

    /** Called on the connection's thread as it ends. */
    protected void connectionEnded(HostConnection c) {
        connections.remove(c);
    }

    /** Stops listening and drops every connection. */
    @Override
    public void close() {
        for (SimTcpServer s : servers) s.close();
        servers.clear();
        disconnectAll();
    }

    String threadPrefix() {
        return threadPrefix;
    }

    String label() {
        return label;
    }
}

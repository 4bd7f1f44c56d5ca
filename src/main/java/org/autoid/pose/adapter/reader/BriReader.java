package org.autoid.pose.adapter.reader;

import org.autoid.pose.adapter.net.HostPort;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

import java.io.IOException;
import java.time.Duration;
import java.time.Instant;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;

/**
 * {@link TagReader} for Intermec readers speaking the Basic Reader Interface (BRI) over any
 * {@link BriLink}.
 *
 * <p>On connect it configures the reader: {@code ATTRIB TAGTYPE=EPCC1G2} (Gen2 tags),
 * {@code ATTRIB ANTS=...}, {@code ATTRIB NOTAGRPT=ON} (so an empty field answers {@code NOTAG}
 * rather than a bare {@code OK>}), and reads {@code VER}. Each {@link #read()} sends
 * {@code READ ANT,EPCID} so every tag line carries its antenna.
 *
 * <p>Failures: an error reply or a broken reply fails that read only. A link that errors or
 * closes, or a reader that stops answering even {@code PING}, is dropped; the next calls
 * reconnect after a back-off that doubles up to {@link BriReaderConfig#backoffMax()}
 * (calls during the back-off fail fast without I/O). Thread-safe: calls are serialised.
 */
public final class BriReader implements TagReader {
    private static final Logger log = LoggerFactory.getLogger(BriReader.class);

    /** The read the driver sends; fields come back space-separated: {@code 1 H3005...}. */
    public static final String READ_COMMAND = "READ ANT,EPCID";

    private final BriLink.Opener opener;
    private final BriReaderConfig config;
    private final String name;
    private final ConnectionKeeper connection;

    private BriChannel channel;
    private List<String> version = List.of();

    public BriReader(BriLink.Opener opener, BriReaderConfig config, String name) {
        this.opener = opener;
        this.config = config;
        this.name = name;
        this.connection = new ConnectionKeeper(log, "BRI reader", name, config.backoffInitial(), config.backoffMax(),
                config.maxAttempts());
    }

    /** A reader on a serial port ({@code /dev/ttyUSB0}, {@code COM3}) at 115200 baud 8N1. */
    public static BriReader serial(String portName) {
        return serial(portName, SerialLink.DEFAULT_BAUD, BriReaderConfig.defaults());
    }

    public static BriReader serial(String portName, int baud, BriReaderConfig config) {
        return new BriReader(SerialLink.opener(portName, baud), config, portName);
    }

    /** A network reader; BRI listens on TCP 2189. */
    public static BriReader tcp(String host, int port) {
        return tcp(host, port, BriReaderConfig.defaults());
    }

    public static BriReader tcp(String host, int port, BriReaderConfig config) {
        int connectTimeout = (int) Math.max(100, Math.min(config.replyTimeout().toMillis() * 2, 5000));
        return new BriReader(TcpLink.opener(host, port, connectTimeout), config, host + ":" + port);
    }

    /** Parses {@code host}, {@code host:port}, {@code [v6addr]:port} or a bare IPv6 address (port 2189 by default). */
    public static BriReader tcp(String hostAndPort, BriReaderConfig config) {
        HostPort a = HostPort.parse(hostAndPort, TcpLink.DEFAULT_PORT);
        return tcp(a.host(), a.port(), config);
    }

    /** Connects now (also resets a {@link ConnectionState#FAILED} reader). */
    public synchronized void connect() throws ReaderException {
        connection.connectRequested();
        if (channel != null) return;
        attemptConnect();
    }

    private volatile String lastReply;

    @Override
    public java.util.Optional<String> lastReply() {
        return java.util.Optional.ofNullable(lastReply);
    }

    @Override
    public synchronized Set<TagRead> read() throws ReaderException {
        BriReply reply = execute(READ_COMMAND);
        List<String> shown = new java.util.ArrayList<>(List.of(READ_COMMAND));
        for (BriLine l : reply.lines()) shown.add(BriReply.text(l));
        if (!shown.get(shown.size() - 1).equals("OK>")) shown.add("OK>");
        lastReply = String.join("\n", shown);
        Instant now = Instant.now();
        Map<String, TagRead> tags = new LinkedHashMap<>();
        for (BriLine line : reply.lines()) {
            if (line instanceof BriLine.Tag t) {
                // One sighting per EPC and antenna: with several antennas, which ones see a tag is what
                // places it (antenna zones); a tag listed twice by the same antenna is one sighting.
                tags.putIfAbsent(t.epcHex() + "@" + t.antenna(), new TagRead(t.epcHex(), t.antenna(), now));
            } else if (!(line instanceof BriLine.NoTag)) {
                // READ ANT,EPCID only prints tag lines; anything else means the reply is not trustworthy.
                log.error("reply to {} from {} discarded: unexpected line '{}'", READ_COMMAND, name, BriReply.text(line));
                throw new BriProtocolException("reply to " + READ_COMMAND + " discarded: unexpected line '"
                        + BriReply.text(line) + "'", false);
            }
        }
        return Collections.unmodifiableSet(new LinkedHashSet<>(tags.values()));
    }

    /**
     * Sends any BRI command (one line, at most 255 characters) and returns its reply; connects
     * first when needed. Error replies throw {@link BriErrorException}.
     */
    public synchronized BriReply execute(String command) throws ReaderException {
        ensureConnected();
        try {
            return channel.command(command);
        } catch (ReaderException e) {
            if (e.linkLost()) dropLink(e.getMessage());
            throw e;
        }
    }

    /**
     * Waits up to {@code duration} for asynchronous reports and dispatches them (for use with
     * {@link BriReaderConfig#eventReports()} when nothing else talks to the reader).
     */
    public synchronized void listen(Duration duration) throws ReaderException {
        ensureConnected();
        try {
            channel.listen(duration);
        } catch (ReaderException e) {
            if (e.linkLost()) dropLink(e.getMessage());
            throw e;
        }
    }

    /** The reader's {@code VER} lines from the last connect. */
    public synchronized List<String> version() {
        return version;
    }

    public String name() {
        return name;
    }

    @Override
    public ConnectionStatus status() {
        return connection.status();
    }

    @Override
    public void addTagListener(TagListener l) {
        connection.addTagListener(l);
    }

    @Override
    public void removeTagListener(TagListener l) {
        connection.removeTagListener(l);
    }

    @Override
    public void addConnectionListener(ConnectionListener l) {
        connection.addConnectionListener(l);
    }

    @Override
    public void removeConnectionListener(ConnectionListener l) {
        connection.removeConnectionListener(l);
    }

    @Override
    public synchronized void close() {
        if (connection.isClosed()) return;
        if (channel != null) channel.link().close();
        channel = null;
        connection.closed();
    }

    private void ensureConnected() throws ReaderException {
        if (channel != null) return;
        connection.checkAttemptAllowed();
        attemptConnect();
    }

    private void attemptConnect() throws ReaderException {
        BriLink link = null;
        try {
            link = opener.open();
            BriChannel ch = new BriChannel(link, config.replyTimeout(), this::dispatchEvent);
            configure(ch);
            channel = ch;
            connection.connected(version.isEmpty() ? "" : version.get(0));
        } catch (IOException | RuntimeException e) {
            if (link != null) link.close();
            throw connection.attemptFailed(e);
        }
    }

    private void configure(BriChannel ch) throws ReaderException {
        // Whatever a previous session left half-sent is discarded by the resync before the first command.
        if (!ch.resync()) throw new ReaderException("reader at " + name + " does not answer PING", true);
        configCommand(ch, "ATTRIB TAGTYPE=EPCC1G2");
        configCommand(ch, "ATTRIB ANTS=" + config.antsAttribute());
        configCommand(ch, "ATTRIB NOTAGRPT=ON");
        version = configCommand(ch, "VER").texts();
        if (config.eventReports()) configCommand(ch, READ_COMMAND + " REPORT=EVENT");
    }

    /** Setup commands are idempotent, so one broken reply is retried instead of failing the connect. */
    private static BriReply configCommand(BriChannel ch, String command) throws ReaderException {
        try {
            return ch.command(command);
        } catch (BriProtocolException e) {
            if (e.linkLost()) throw e;
            log.warn("retrying '{}' once: {}", command, e.getMessage());
            return ch.command(command);
        }
    }

    private void dropLink(String reason) {
        if (channel != null) channel.link().close();
        channel = null;
        connection.linkLost(reason);
    }

    private void dispatchEvent(BriLine.Event ev) {
        if (ev.tag().isEmpty()) {
            log.info("reader {} event: {}", name, ev.raw());
            return;
        }
        BriLine.Tag t = ev.tag().get();
        connection.tagSeen(new TagRead(t.epcHex(), t.antenna(), Instant.now()));
    }
}

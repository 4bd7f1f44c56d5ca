package org.autoid.pose.adapter.reader.llrp;

import org.autoid.pose.adapter.net.HostPort;
import org.autoid.pose.adapter.reader.BriLink;
import org.autoid.pose.adapter.reader.ConnectionKeeper;
import org.autoid.pose.adapter.reader.ConnectionListener;
import org.autoid.pose.adapter.reader.ConnectionState;
import org.autoid.pose.adapter.reader.ConnectionStatus;
import org.autoid.pose.adapter.reader.ReaderException;
import org.autoid.pose.adapter.reader.TagListener;
import org.autoid.pose.adapter.reader.TagRead;
import org.autoid.pose.adapter.reader.TagReader;
import org.autoid.pose.adapter.reader.TcpLink;
import org.llrp.ltk.generated.enumerations.ConnectionAttemptStatusType;
import org.llrp.ltk.generated.enumerations.ROSpecEventType;
import org.llrp.ltk.generated.messages.ADD_ROSPEC_RESPONSE;
import org.llrp.ltk.generated.messages.CLOSE_CONNECTION;
import org.llrp.ltk.generated.messages.CLOSE_CONNECTION_RESPONSE;
import org.llrp.ltk.generated.messages.DELETE_ROSPEC_RESPONSE;
import org.llrp.ltk.generated.messages.ENABLE_EVENTS_AND_REPORTS;
import org.llrp.ltk.generated.messages.ENABLE_ROSPEC_RESPONSE;
import org.llrp.ltk.generated.messages.ERROR_MESSAGE;
import org.llrp.ltk.generated.messages.GET_READER_CAPABILITIES_RESPONSE;
import org.llrp.ltk.generated.messages.KEEPALIVE;
import org.llrp.ltk.generated.messages.READER_EVENT_NOTIFICATION;
import org.llrp.ltk.generated.messages.RO_ACCESS_REPORT;
import org.llrp.ltk.generated.messages.SET_READER_CONFIG_RESPONSE;
import org.llrp.ltk.generated.parameters.ConnectionAttemptEvent;
import org.llrp.ltk.generated.parameters.GeneralDeviceCapabilities;
import org.llrp.ltk.generated.parameters.ReaderEventNotificationData;
import org.llrp.ltk.generated.parameters.TagReportData;
import org.llrp.ltk.types.LLRPMessage;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

import java.io.IOException;
import java.time.Duration;
import java.time.Instant;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.Map;
import java.util.Optional;
import java.util.Set;

/**
 * {@link TagReader} for readers speaking EPCglobal LLRP 1.0.1 over TCP (port 5084): Impinj
 * Speedway/R700, Zebra FX and most fixed UHF readers. Messages are the LLRP Toolkit's classes.
 *
 * <p>On connect: wait for the reader's {@code READER_EVENT_NOTIFICATION} with a
 * {@code ConnectionAttemptEvent} (anything but {@code Success} fails the attempt),
 * {@code GET_READER_CAPABILITIES} (identity, antenna count), {@code SET_READER_CONFIG}
 * (factory reset, keepalive, ROSpec events), {@code DELETE_ROSPEC} 0, {@code ADD_ROSPEC}
 * with the chosen antennas, {@code ENABLE_ROSPEC}, {@code ENABLE_EVENTS_AND_REPORTS}.
 * Then the reader pushes {@code RO_ACCESS_REPORT}s; each {@link #read()} handles what has
 * arrived and returns the tags reported since the previous read ({@link LlrpReaderConfig.Mode#CONTINUOUS})
 * or in the last finished round ({@link LlrpReaderConfig.Mode#PERIODIC}).
 *
 * <p>Failures: an error status fails the connect; a malformed frame, a frame left unfinished,
 * EOF, a link error or {@code silenceTimeout} without a single message (keepalives included)
 * drop the link with one log line; the next calls reconnect after a back-off that doubles up
 * to {@code backoffMax}, failing fast without I/O in between, as {@code BriReader} does.
 * {@link #close()} deletes the ROSpec and sends {@code CLOSE_CONNECTION}. Thread-safe: calls
 * are serialised; listeners run on the calling thread.
 */
public final class LlrpReader implements TagReader {
    private static final Logger log = LoggerFactory.getLogger(LlrpReader.class);
    /** IANA private enterprise number in {@code DeviceManufacturerName}. */
    private static final Map<Long, String> MANUFACTURERS = Map.of(25882L, "Impinj");
    private static final Duration DRAIN_BUDGET = Duration.ofMillis(200);
    private static final Duration CLOSE_TIMEOUT = Duration.ofSeconds(1);

    private final BriLink.Opener opener;
    private final LlrpReaderConfig config;
    private final String name;
    private final ConnectionKeeper connection;

    private LlrpChannel channel;
    /** The last report as it came (the teaching view shows it as XML, {@link #lastReply()}). */
    private volatile RO_ACCESS_REPORT lastReport;
    private String identity = "";

    private final Map<String, TagRead> sinceLastRead = new LinkedHashMap<>();
    private final Map<String, TagRead> currentRound = new LinkedHashMap<>();
    private Set<TagRead> lastRound = Set.of();
    private long lastRoundEndNanos;
    private boolean roundEnded;
    private long reports;

    public LlrpReader(BriLink.Opener opener, LlrpReaderConfig config, String name) {
        this.opener = opener;
        this.config = config;
        this.name = name;
        this.connection = new ConnectionKeeper(log, "LLRP reader", name, config.backoffInitial(), config.backoffMax(),
                config.maxAttempts());
    }

    /** {@code host}, {@code host:port}, {@code [v6addr]:port}; port 5084 by default. */
    public static LlrpReader tcp(String hostAndPort, LlrpReaderConfig config) {
        HostPort a = HostPort.parse(hostAndPort, LlrpReaderConfig.DEFAULT_PORT);
        int connectTimeout = (int) Math.max(100, Math.min(config.responseTimeout().toMillis(), 5000));
        return new LlrpReader(TcpLink.opener(a.host(), a.port(), connectTimeout), config, a.toString());
    }

    /** Connects now (also resets a {@link ConnectionState#FAILED} reader). */
    public synchronized void connect() throws ReaderException {
        connection.connectRequested();
        if (channel != null) return;
        attemptConnect();
    }

    @Override
    public synchronized Set<TagRead> read() throws ReaderException {
        ensureConnected();
        try {
            channel.drain(DRAIN_BUDGET);
            long silent = System.nanoTime() - channel.lastReceivedNanos();
            if (silent > config.silenceTimeout().toNanos()) {
                throw new ReaderException("no message from " + name + " for " + silent / 1_000_000 + " ms (keepalive every "
                        + config.keepalive().toMillis() + " ms)", true);
            }
        } catch (ReaderException e) {
            if (e.linkLost()) dropLink(e.getMessage());
            throw e;
        }
        if (config.mode() == LlrpReaderConfig.Mode.CONTINUOUS) {
            Set<TagRead> out = Collections.unmodifiableSet(new LinkedHashSet<>(sinceLastRead.values()));
            sinceLastRead.clear();
            return out;
        }
        if (!roundEnded) {
            // not an empty field: the first round since connecting is still running (counts as no read)
            throw new ReaderException("first inventory round on " + name + " not finished yet", false);
        }
        long stale = System.nanoTime() - lastRoundEndNanos;
        long allowed = config.period().toNanos() * 3 + config.responseTimeout().toNanos();
        if (stale > allowed) {
            throw new ReaderException("no inventory round ended on " + name + " for " + stale / 1_000_000 + " ms", false);
        }
        return lastRound;
    }

    /** Manufacturer, model, firmware and antenna count from the last connect's capabilities. */
    public synchronized String identity() {
        return identity;
    }

    /** RO_ACCESS_REPORTs handled since this reader was made. */
    public synchronized long reportsReceived() {
        return reports;
    }

    public String name() {
        return name;
    }

    /** The last RO_ACCESS_REPORT in LTK's XML form (the window's Auto-ID tab, step 1). */
    @Override
    public Optional<String> lastReply() {
        RO_ACCESS_REPORT r = lastReport;
        if (r == null) return Optional.empty();
        try {
            return Optional.of("RO_ACCESS_REPORT\n" + r.toXMLString());
        } catch (org.llrp.ltk.exceptions.InvalidLLRPMessageException e) {
            return Optional.of("RO_ACCESS_REPORT (not shown as XML: " + e.getMessage() + ")");
        }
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

    /** Deletes the ROSpec (the reader stops inventorying), {@code CLOSE_CONNECTION}, closes the socket. */
    @Override
    public synchronized void close() {
        if (connection.isClosed()) return;
        if (channel != null) {
            try {
                channel.transact(LlrpMessages.deleteRoSpec(LlrpMessages.ROSPEC_ID), DELETE_ROSPEC_RESPONSE.class, CLOSE_TIMEOUT);
                LLRPMessage r = channel.transact(new CLOSE_CONNECTION(), CLOSE_CONNECTION_RESPONSE.class, CLOSE_TIMEOUT);
                LlrpMessages.requireSuccess("CLOSE_CONNECTION", r);
            } catch (ReaderException e) {
                log.debug("closing {} uncleanly: {}", name, e.getMessage());
            }
            channel.link().close();
            channel = null;
        }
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
            LlrpChannel ch = new LlrpChannel(link, config.responseTimeout(), config.maxFrame(), this::onAsync);
            configure(ch);
            channel = ch;
            sinceLastRead.clear();
            currentRound.clear();
            lastRound = Set.of();
            lastRoundEndNanos = System.nanoTime();
            roundEnded = false;
            connection.connected(identity);
        } catch (IOException | RuntimeException e) {
            if (link != null) link.close();
            throw connection.attemptFailed(e);
        }
    }

    private void configure(LlrpChannel ch) throws ReaderException {
        LLRPMessage first = ch.await(LlrpReader::isConnectionAttempt, config.responseTimeout(),
                "connection event (READER_EVENT_NOTIFICATION with ConnectionAttemptEvent)");
        ConnectionAttemptEvent attempt = ((READER_EVENT_NOTIFICATION) first).getReaderEventNotificationData()
                .getConnectionAttemptEvent();
        if (attempt.getStatus() == null || attempt.getStatus().intValue() != ConnectionAttemptStatusType.Success) {
            throw new ReaderException("reader at " + name + " refused the connection: "
                    + (attempt.getStatus() == null ? "no status" : attempt.getStatus().toString()), true);
        }
        LLRPMessage caps = ch.transact(LlrpMessages.getCapabilities(), GET_READER_CAPABILITIES_RESPONSE.class);
        LlrpMessages.requireSuccess("GET_READER_CAPABILITIES", caps);
        identity = describe(((GET_READER_CAPABILITIES_RESPONSE) caps).getGeneralDeviceCapabilities());
        checkAntennas(((GET_READER_CAPABILITIES_RESPONSE) caps).getGeneralDeviceCapabilities());
        LlrpMessages.requireSuccess("SET_READER_CONFIG",
                ch.transact(LlrpMessages.setReaderConfig(config), SET_READER_CONFIG_RESPONSE.class));
        LlrpMessages.requireSuccess("DELETE_ROSPEC", ch.transact(LlrpMessages.deleteRoSpec(0), DELETE_ROSPEC_RESPONSE.class));
        LlrpMessages.requireSuccess("ADD_ROSPEC", ch.transact(LlrpMessages.addRoSpec(config), ADD_ROSPEC_RESPONSE.class));
        LlrpMessages.requireSuccess("ENABLE_ROSPEC",
                ch.transact(LlrpMessages.enableRoSpec(LlrpMessages.ROSPEC_ID), ENABLE_ROSPEC_RESPONSE.class));
        // only needed when the reader holds reports for a reconnecting client; harmless otherwise (§14.1.6)
        ch.send(new ENABLE_EVENTS_AND_REPORTS());
    }

    private static boolean isConnectionAttempt(LLRPMessage m) {
        return m instanceof READER_EVENT_NOTIFICATION r && r.getReaderEventNotificationData() != null
                && r.getReaderEventNotificationData().getConnectionAttemptEvent() != null;
    }

    private static String describe(GeneralDeviceCapabilities g) {
        if (g == null) return "LLRP reader (no device capabilities reported)";
        long pen = g.getDeviceManufacturerName() == null ? 0 : g.getDeviceManufacturerName().toLong();
        String maker = MANUFACTURERS.getOrDefault(pen, "manufacturer");
        return maker + " (PEN " + pen + "), model " + (g.getModelName() == null ? "?" : g.getModelName().toLong())
                + ", firmware " + (g.getReaderFirmwareVersion() == null ? "?" : g.getReaderFirmwareVersion().toString())
                + ", " + (g.getMaxNumberOfAntennaSupported() == null ? "?" : g.getMaxNumberOfAntennaSupported().intValue())
                + " antennas";
    }

    private void checkAntennas(GeneralDeviceCapabilities g) throws ReaderException {
        if (g == null || g.getMaxNumberOfAntennaSupported() == null) return;
        int max = g.getMaxNumberOfAntennaSupported().intValue();
        for (int a : config.antennas()) {
            if (a > max) {
                throw new ReaderException("antenna " + a + " requested but " + name + " has " + max + " antennas", false);
            }
        }
    }

    /** Everything that is not a response: reports, events, keepalives, stray errors. */
    private void onAsync(LLRPMessage m) {
        if (m instanceof RO_ACCESS_REPORT r) {
            reports++;
            lastReport = r;
            Instant now = Instant.now();
            if (r.getTagReportDataList() == null) return;
            for (TagReportData d : r.getTagReportDataList()) {
                Optional<TagRead> t;
                try {
                    t = LlrpTagReports.toTagRead(d, now);
                } catch (RuntimeException e) {
                    log.warn("tag report from {} skipped: {}", name, e.getMessage());
                    continue;
                }
                if (t.isEmpty()) {
                    log.warn("tag report from {} without EPC bits skipped", name);
                    continue;
                }
                sighted(t.get());
            }
        } else if (m instanceof READER_EVENT_NOTIFICATION n) {
            onEvent(n.getReaderEventNotificationData());
        } else if (m instanceof KEEPALIVE) {
            log.trace("keepalive from {}", name);
        } else if (m instanceof ERROR_MESSAGE e) {
            log.warn("reader {} sent ERROR_MESSAGE: {}", name, LlrpMessages.status(e)
                    .map(s -> LlrpMessages.statusName(s) + " " + LlrpMessages.description(s)).orElse("no status"));
        } else {
            log.debug("reader {} sent {} (ignored)", name, m.getName());
        }
    }

    private void sighted(TagRead t) {
        if (config.mode() == LlrpReaderConfig.Mode.CONTINUOUS) sinceLastRead.put(t.epcHex(), t);
        else currentRound.put(t.epcHex(), t);
        connection.tagSeen(t);
    }

    private void onEvent(ReaderEventNotificationData d) {
        if (d == null) return;
        if (d.getROSpecEvent() != null && d.getROSpecEvent().getEventType() != null
                && d.getROSpecEvent().getEventType().intValue() == ROSpecEventType.End_Of_ROSpec) {
            lastRound = Collections.unmodifiableSet(new LinkedHashSet<>(currentRound.values()));
            currentRound.clear();
            lastRoundEndNanos = System.nanoTime();
            roundEnded = true;
        } else if (d.getConnectionCloseEvent() != null) {
            log.warn("reader {} is closing the connection", name);
        } else if (d.getAntennaEvent() != null) {
            log.warn("reader {}: antenna {} {}", name, d.getAntennaEvent().getAntennaID(), d.getAntennaEvent().getEventType());
        } else if (d.getReaderExceptionEvent() != null) {
            log.warn("reader {} exception: {}", name, d.getReaderExceptionEvent().getMessage());
        } else if (d.getConnectionAttemptEvent() != null) {
            log.info("reader {}: {}", name, d.getConnectionAttemptEvent().getStatus());
        } else if (d.getROSpecEvent() == null) {
            log.debug("reader {} event ignored", name);
        }
    }

    private void dropLink(String reason) {
        if (channel != null) channel.link().close();
        channel = null;
        connection.linkLost(reason);
    }
}

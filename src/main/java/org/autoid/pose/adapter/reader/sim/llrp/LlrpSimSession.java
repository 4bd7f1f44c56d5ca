package org.autoid.pose.adapter.reader.sim.llrp;

import org.autoid.pose.adapter.reader.sim.SimTag;
import org.autoid.pose.adapter.reader.sim.TagField;
import org.llrp.ltk.generated.enumerations.AirProtocolsArray;
import org.llrp.ltk.generated.enumerations.ConnectionAttemptStatusType;
import org.llrp.ltk.generated.enumerations.KeepaliveTriggerType;
import org.llrp.ltk.generated.enumerations.NotificationEventType;
import org.llrp.ltk.generated.enumerations.ROSpecEventType;
import org.llrp.ltk.generated.enumerations.ROSpecStartTriggerType;
import org.llrp.ltk.generated.enumerations.ROSpecStopTriggerType;
import org.llrp.ltk.generated.enumerations.StatusCode;
import org.llrp.ltk.generated.interfaces.AirProtocolEPCMemorySelector;
import org.llrp.ltk.generated.interfaces.SpecParameter;
import org.llrp.ltk.generated.messages.ADD_ROSPEC;
import org.llrp.ltk.generated.messages.ADD_ROSPEC_RESPONSE;
import org.llrp.ltk.generated.messages.CLOSE_CONNECTION;
import org.llrp.ltk.generated.messages.CLOSE_CONNECTION_RESPONSE;
import org.llrp.ltk.generated.messages.DELETE_ROSPEC;
import org.llrp.ltk.generated.messages.DELETE_ROSPEC_RESPONSE;
import org.llrp.ltk.generated.messages.DISABLE_ROSPEC;
import org.llrp.ltk.generated.messages.DISABLE_ROSPEC_RESPONSE;
import org.llrp.ltk.generated.messages.ENABLE_EVENTS_AND_REPORTS;
import org.llrp.ltk.generated.messages.ENABLE_ROSPEC;
import org.llrp.ltk.generated.messages.ENABLE_ROSPEC_RESPONSE;
import org.llrp.ltk.generated.messages.ERROR_MESSAGE;
import org.llrp.ltk.generated.messages.GET_READER_CAPABILITIES;
import org.llrp.ltk.generated.messages.GET_READER_CAPABILITIES_RESPONSE;
import org.llrp.ltk.generated.messages.KEEPALIVE;
import org.llrp.ltk.generated.messages.KEEPALIVE_ACK;
import org.llrp.ltk.generated.messages.READER_EVENT_NOTIFICATION;
import org.llrp.ltk.generated.messages.RO_ACCESS_REPORT;
import org.llrp.ltk.generated.messages.SET_READER_CONFIG;
import org.llrp.ltk.generated.messages.SET_READER_CONFIG_RESPONSE;
import org.llrp.ltk.generated.messages.START_ROSPEC;
import org.llrp.ltk.generated.messages.START_ROSPEC_RESPONSE;
import org.llrp.ltk.generated.messages.STOP_ROSPEC;
import org.llrp.ltk.generated.messages.STOP_ROSPEC_RESPONSE;
import org.llrp.ltk.generated.parameters.AISpec;
import org.llrp.ltk.generated.parameters.AntennaID;
import org.llrp.ltk.generated.parameters.C1G2EPCMemorySelector;
import org.llrp.ltk.generated.parameters.C1G2_PC;
import org.llrp.ltk.generated.parameters.ConnectionAttemptEvent;
import org.llrp.ltk.generated.parameters.EPCData;
import org.llrp.ltk.generated.parameters.EPC_96;
import org.llrp.ltk.generated.parameters.EventNotificationState;
import org.llrp.ltk.generated.parameters.FirstSeenTimestampUTC;
import org.llrp.ltk.generated.parameters.GPIOCapabilities;
import org.llrp.ltk.generated.parameters.GeneralDeviceCapabilities;
import org.llrp.ltk.generated.parameters.InventoryParameterSpec;
import org.llrp.ltk.generated.parameters.LLRPStatus;
import org.llrp.ltk.generated.parameters.LastSeenTimestampUTC;
import org.llrp.ltk.generated.parameters.PeakRSSI;
import org.llrp.ltk.generated.parameters.PerAntennaAirProtocol;
import org.llrp.ltk.generated.parameters.ROSpec;
import org.llrp.ltk.generated.parameters.ROSpecEvent;
import org.llrp.ltk.generated.parameters.ReaderEventNotificationData;
import org.llrp.ltk.generated.parameters.ReceiveSensitivityTableEntry;
import org.llrp.ltk.generated.parameters.TagReportContentSelector;
import org.llrp.ltk.generated.parameters.TagReportData;
import org.llrp.ltk.generated.parameters.UTCTimestamp;
import org.llrp.ltk.types.Bit;
import org.llrp.ltk.types.BitArray_HEX;
import org.llrp.ltk.types.Integer96_HEX;
import org.llrp.ltk.types.LLRPMessage;
import org.llrp.ltk.types.SignedByte;
import org.llrp.ltk.types.SignedShort;
import org.llrp.ltk.types.UTF8String_UTF_8;
import org.llrp.ltk.types.UnsignedInteger;
import org.llrp.ltk.types.UnsignedLong_DATETIME;
import org.llrp.ltk.types.UnsignedShort;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;

/**
 * What one connected LLRP host sees of the simulated reader: its configuration (keepalive,
 * ROSpec events), its ROSpecs and their inventory rounds over the shared {@link TagField}.
 * Pure: requests in, messages out, time passed in; no threads or sockets.
 *
 * <p>Understood: GET_READER_CAPABILITIES, SET_READER_CONFIG (ResetToFactoryDefault,
 * KeepaliveSpec, ROSpec event notification), ADD/DELETE/ENABLE/DISABLE/START/STOP_ROSPEC,
 * ENABLE_EVENTS_AND_REPORTS, KEEPALIVE_ACK, CLOSE_CONNECTION. Anything else answers
 * ERROR_MESSAGE {@code M_UnsupportedMessage}. ROSpecs: start trigger Null (START_ROSPEC),
 * Immediate or Periodic; stop trigger Null or Duration; report trigger
 * {@code Upon_N_Tags_Or_End_Of_AISpec/ROSpec} with N (0 = at the end only).
 */
final class LlrpSimSession {
    /** A reader-initiated message counter distinct from the host's IDs (for logs only). */
    private long nextOwnId = 1_000_000;

    private final TagField field;
    private final int antennaCount;
    private final long roundMs;
    private final Identity identity;

    private long keepaliveMs;
    private boolean roSpecEvents;
    private final Map<Long, SimRoSpec> roSpecs = new LinkedHashMap<>();
    private long lastKeepaliveMs = -1;
    private long keepaliveAcks;
    private boolean closeRequested;

    record Identity(long manufacturerPen, long model, String firmware) {}

    LlrpSimSession(TagField field, int antennaCount, long roundMs, Identity identity) {
        this.field = field;
        this.antennaCount = antennaCount;
        this.roundMs = roundMs;
        this.identity = identity;
    }

    boolean closeRequested() {
        return closeRequested;
    }

    long keepaliveAcks() {
        return keepaliveAcks;
    }

    /** The first message on a connection: {@code ConnectionAttemptEvent} with this status. */
    LLRPMessage connectionEvent(int status, long wallMicros) {
        ConnectionAttemptEvent e = new ConnectionAttemptEvent();
        e.setStatus(new ConnectionAttemptStatusType(status));
        ReaderEventNotificationData d = eventData(wallMicros);
        d.setConnectionAttemptEvent(e);
        return notification(d);
    }

    /** A request from the host → the responses (the request's message ID). */
    List<LLRPMessage> handle(LLRPMessage m, long nowMs) {
        List<LLRPMessage> out = new ArrayList<>();
        LLRPMessage r;
        if (m instanceof GET_READER_CAPABILITIES) r = capabilities();
        else if (m instanceof SET_READER_CONFIG c) r = setConfig(c);
        else if (m instanceof ADD_ROSPEC a) r = addRoSpec(a);
        else if (m instanceof DELETE_ROSPEC d) r = deleteRoSpec(d);
        else if (m instanceof ENABLE_ROSPEC e) r = enableRoSpec(e, nowMs);
        else if (m instanceof DISABLE_ROSPEC d) r = disableRoSpec(d);
        else if (m instanceof START_ROSPEC s) r = startRoSpec(s, nowMs);
        else if (m instanceof STOP_ROSPEC s) r = stopRoSpec(s);
        else if (m instanceof CLOSE_CONNECTION) {
            CLOSE_CONNECTION_RESPONSE c = new CLOSE_CONNECTION_RESPONSE();
            c.setLLRPStatus(success());
            closeRequested = true;
            r = c;
        } else if (m instanceof KEEPALIVE_ACK) {
            keepaliveAcks++;
            return out;
        } else if (m instanceof ENABLE_EVENTS_AND_REPORTS) {
            return out;
        } else {
            ERROR_MESSAGE e = new ERROR_MESSAGE();
            e.setLLRPStatus(status(StatusCode.M_UnsupportedMessage, m.getName() + " is not simulated"));
            r = e;
        }
        r.setMessageID(m.getMessageID());
        out.add(r);
        return out;
    }

    /** Time passes: keepalives, inventory rounds, reports, ROSpec events. */
    List<LLRPMessage> tick(long nowMs, long wallMicros) {
        List<LLRPMessage> out = new ArrayList<>();
        if (keepaliveMs > 0 && (lastKeepaliveMs < 0 || nowMs - lastKeepaliveMs >= keepaliveMs)) {
            lastKeepaliveMs = nowMs;
            out.add(own(new KEEPALIVE()));
        }
        for (SimRoSpec s : roSpecs.values()) s.tick(nowMs, wallMicros, out);
        return out;
    }

    // ---- requests ----

    private GET_READER_CAPABILITIES_RESPONSE capabilities() {
        GeneralDeviceCapabilities g = new GeneralDeviceCapabilities();
        g.setMaxNumberOfAntennaSupported(new UnsignedShort(antennaCount));
        g.setCanSetAntennaProperties(new Bit(false));
        g.setHasUTCClockCapability(new Bit(true));
        g.setDeviceManufacturerName(new UnsignedInteger(identity.manufacturerPen()));
        g.setModelName(new UnsignedInteger(identity.model()));
        g.setReaderFirmwareVersion(new UTF8String_UTF_8(identity.firmware()));
        ReceiveSensitivityTableEntry rs = new ReceiveSensitivityTableEntry();
        rs.setIndex(new UnsignedShort(1));
        rs.setReceiveSensitivityValue(new SignedShort(0));
        g.addToReceiveSensitivityTableEntryList(rs);
        GPIOCapabilities gpio = new GPIOCapabilities();
        gpio.setNumGPIs(new UnsignedShort(0));
        gpio.setNumGPOs(new UnsignedShort(0));
        g.setGPIOCapabilities(gpio);
        for (int a = 1; a <= antennaCount; a++) {
            PerAntennaAirProtocol p = new PerAntennaAirProtocol();
            p.setAntennaID(new UnsignedShort(a));
            AirProtocolsArray protocols = new AirProtocolsArray();
            protocols.add(new org.llrp.ltk.types.UnsignedByte(AirProtocolsArray.EPCGlobalClass1Gen2));
            p.setProtocolID(protocols);
            g.addToPerAntennaAirProtocolList(p);
        }
        GET_READER_CAPABILITIES_RESPONSE r = new GET_READER_CAPABILITIES_RESPONSE();
        r.setLLRPStatus(success());
        r.setGeneralDeviceCapabilities(g);
        return r;
    }

    private SET_READER_CONFIG_RESPONSE setConfig(SET_READER_CONFIG c) {
        if (c.getResetToFactoryDefault() != null && c.getResetToFactoryDefault().toBoolean()) {
            roSpecs.clear();
            keepaliveMs = 0;
            roSpecEvents = false;
        }
        if (c.getKeepaliveSpec() != null) {
            boolean periodic = c.getKeepaliveSpec().getKeepaliveTriggerType() != null
                    && c.getKeepaliveSpec().getKeepaliveTriggerType().intValue() == KeepaliveTriggerType.Periodic;
            keepaliveMs = periodic && c.getKeepaliveSpec().getPeriodicTriggerValue() != null
                    ? c.getKeepaliveSpec().getPeriodicTriggerValue().toLong() : 0;
            lastKeepaliveMs = -1;
        }
        if (c.getReaderEventNotificationSpec() != null && c.getReaderEventNotificationSpec().getEventNotificationStateList() != null) {
            for (EventNotificationState s : c.getReaderEventNotificationSpec().getEventNotificationStateList()) {
                if (s.getEventType() != null && s.getEventType().intValue() == NotificationEventType.ROSpec_Event) {
                    roSpecEvents = s.getNotificationState() != null && s.getNotificationState().toBoolean();
                }
            }
        }
        SET_READER_CONFIG_RESPONSE r = new SET_READER_CONFIG_RESPONSE();
        r.setLLRPStatus(success());
        return r;
    }

    private ADD_ROSPEC_RESPONSE addRoSpec(ADD_ROSPEC a) {
        ADD_ROSPEC_RESPONSE r = new ADD_ROSPEC_RESPONSE();
        ROSpec spec = a.getROSpec();
        String problem = validate(spec);
        if (problem != null) {
            r.setLLRPStatus(status(StatusCode.M_ParameterError, problem));
            return r;
        }
        roSpecs.put(spec.getROSpecID().toLong(), new SimRoSpec(spec));
        r.setLLRPStatus(success());
        return r;
    }

    private String validate(ROSpec spec) {
        if (spec == null || spec.getROSpecID() == null) return "no ROSpec";
        long id = spec.getROSpecID().toLong();
        if (id == 0) return "ROSpecID 0 is reserved";
        if (roSpecs.containsKey(id)) return "ROSpec " + id + " already exists";
        if (spec.getROBoundarySpec() == null || spec.getROBoundarySpec().getROSpecStartTrigger() == null
                || spec.getROBoundarySpec().getROSpecStopTrigger() == null) return "ROBoundarySpec missing";
        AISpec ai = aiSpec(spec);
        if (ai == null) return "no AISpec";
        if (ai.getInventoryParameterSpecList() == null || ai.getInventoryParameterSpecList().isEmpty()) return "no InventoryParameterSpec";
        for (InventoryParameterSpec p : ai.getInventoryParameterSpecList()) {
            if (p.getProtocolID() == null || p.getProtocolID().intValue() != 1) return "only EPCGlobalClass1Gen2 is simulated";
        }
        if (ai.getAntennaIDs() != null) {
            for (int i = 0; i < ai.getAntennaIDs().size(); i++) {
                int ant = ai.getAntennaIDs().get(i).intValue();
                if (ant > antennaCount) return "antenna " + ant + " does not exist (" + antennaCount + " antennas)";
            }
        }
        return null;
    }

    private static AISpec aiSpec(ROSpec spec) {
        if (spec.getSpecParameterList() == null) return null;
        for (SpecParameter p : spec.getSpecParameterList()) if (p instanceof AISpec a) return a;
        return null;
    }

    private DELETE_ROSPEC_RESPONSE deleteRoSpec(DELETE_ROSPEC d) {
        DELETE_ROSPEC_RESPONSE r = new DELETE_ROSPEC_RESPONSE();
        long id = d.getROSpecID() == null ? 0 : d.getROSpecID().toLong();
        if (id == 0) roSpecs.clear();
        else if (roSpecs.remove(id) == null) {
            r.setLLRPStatus(status(StatusCode.M_FieldError, "no ROSpec " + id));
            return r;
        }
        r.setLLRPStatus(success());
        return r;
    }

    private ENABLE_ROSPEC_RESPONSE enableRoSpec(ENABLE_ROSPEC e, long nowMs) {
        ENABLE_ROSPEC_RESPONSE r = new ENABLE_ROSPEC_RESPONSE();
        SimRoSpec s = e.getROSpecID() == null ? null : roSpecs.get(e.getROSpecID().toLong());
        if (s == null) {
            r.setLLRPStatus(status(StatusCode.M_FieldError, "no such ROSpec"));
            return r;
        }
        s.enable(nowMs);
        r.setLLRPStatus(success());
        return r;
    }

    private DISABLE_ROSPEC_RESPONSE disableRoSpec(DISABLE_ROSPEC d) {
        DISABLE_ROSPEC_RESPONSE r = new DISABLE_ROSPEC_RESPONSE();
        long id = d.getROSpecID() == null ? 0 : d.getROSpecID().toLong();
        for (Map.Entry<Long, SimRoSpec> s : roSpecs.entrySet()) if (id == 0 || s.getKey() == id) s.getValue().disable();
        r.setLLRPStatus(success());
        return r;
    }

    private START_ROSPEC_RESPONSE startRoSpec(START_ROSPEC st, long nowMs) {
        START_ROSPEC_RESPONSE r = new START_ROSPEC_RESPONSE();
        SimRoSpec s = st.getROSpecID() == null ? null : roSpecs.get(st.getROSpecID().toLong());
        if (s == null || !s.enabled) {
            r.setLLRPStatus(status(StatusCode.M_FieldError, "no enabled ROSpec with that ID"));
            return r;
        }
        s.start(nowMs);
        r.setLLRPStatus(success());
        return r;
    }

    private STOP_ROSPEC_RESPONSE stopRoSpec(STOP_ROSPEC st) {
        STOP_ROSPEC_RESPONSE r = new STOP_ROSPEC_RESPONSE();
        SimRoSpec s = st.getROSpecID() == null ? null : roSpecs.get(st.getROSpecID().toLong());
        if (s == null) {
            r.setLLRPStatus(status(StatusCode.M_FieldError, "no such ROSpec"));
            return r;
        }
        s.stopNow = true;
        r.setLLRPStatus(success());
        return r;
    }

    // ---- ROSpec execution ----

    /** One ROSpec's state machine: Disabled → Inactive → Active (LLRP 1.0.1 §10.2.1.1). */
    private final class SimRoSpec {
        final long id;
        final int startType, stopType;
        final long periodMs, offsetMs, durationMs;
        final Set<Integer> antennas = new LinkedHashSet<>();
        final int reportN;
        final boolean reportAtEndOnly;
        final TagReportContentSelector selector;
        boolean enabled, active, stopNow;
        long nextStartMs = Long.MAX_VALUE, activeSinceMs, lastRoundMs;
        final Map<String, SimTag> seen = new LinkedHashMap<>();
        final List<SimTag> pending = new ArrayList<>();

        SimRoSpec(ROSpec spec) {
            id = spec.getROSpecID().toLong();
            var start = spec.getROBoundarySpec().getROSpecStartTrigger();
            var stop = spec.getROBoundarySpec().getROSpecStopTrigger();
            startType = start.getROSpecStartTriggerType() == null ? 0 : start.getROSpecStartTriggerType().intValue();
            stopType = stop.getROSpecStopTriggerType() == null ? 0 : stop.getROSpecStopTriggerType().intValue();
            durationMs = stop.getDurationTriggerValue() == null ? 0 : stop.getDurationTriggerValue().toLong();
            var p = start.getPeriodicTriggerValue();
            periodMs = p == null || p.getPeriod() == null ? 0 : p.getPeriod().toLong();
            offsetMs = p == null || p.getOffset() == null ? 0 : p.getOffset().toLong();
            AISpec ai = aiSpec(spec);
            boolean all = ai.getAntennaIDs() == null || ai.getAntennaIDs().size() == 0;
            if (!all) for (int i = 0; i < ai.getAntennaIDs().size(); i++) {
                int a = ai.getAntennaIDs().get(i).intValue();
                if (a == 0) all = true;
                antennas.add(a);
            }
            if (all) for (int a = 1; a <= antennaCount; a++) antennas.add(a);
            var rs = spec.getROReportSpec();
            // N = 0: one report when the ROSpec (or AISpec) ends; N > 0: every N tags as well
            reportN = rs == null || rs.getN() == null ? 0 : rs.getN().intValue();
            reportAtEndOnly = reportN == 0;
            selector = rs == null ? null : rs.getTagReportContentSelector();
        }

        void enable(long nowMs) {
            enabled = true;
            if (startType == ROSpecStartTriggerType.Immediate) nextStartMs = nowMs;
            else if (startType == ROSpecStartTriggerType.Periodic) nextStartMs = nowMs + offsetMs;
        }

        void disable() {
            enabled = false;
            active = false;
            nextStartMs = Long.MAX_VALUE;
        }

        void start(long nowMs) {
            nextStartMs = nowMs;
        }

        void tick(long nowMs, long wallMicros, List<LLRPMessage> out) {
            if (!enabled) return;
            if (!active && nowMs >= nextStartMs) {
                active = true;
                activeSinceMs = nowMs;
                lastRoundMs = nowMs - roundMs;
                seen.clear();
                if (startType == ROSpecStartTriggerType.Periodic && periodMs > 0) nextStartMs = nextStartMs + periodMs;
                else nextStartMs = Long.MAX_VALUE;
                if (roSpecEvents) out.add(roSpecEvent(ROSpecEventType.Start_Of_ROSpec, wallMicros));
            }
            if (!active) return;
            if (nowMs - lastRoundMs >= roundMs) {
                lastRoundMs = nowMs;
                for (SimTag t : field.visible(nowMs, antennas)) {
                    seen.put(t.epcHex(), t);
                    pending.add(t);
                }
                if (!reportAtEndOnly) {
                    int n = Math.max(1, reportN);
                    while (pending.size() >= n) {
                        out.add(report(pending.subList(0, n), wallMicros));
                        pending.subList(0, n).clear();
                    }
                }
            }
            boolean ends = stopNow || (stopType == ROSpecStopTriggerType.Duration && durationMs > 0
                    && nowMs - activeSinceMs >= durationMs);
            if (ends) {
                stopNow = false;
                active = false;
                if (!seen.isEmpty()) out.add(report(List.copyOf(seen.values()), wallMicros));
                pending.clear();
                seen.clear();
                if (roSpecEvents) out.add(roSpecEvent(ROSpecEventType.End_Of_ROSpec, wallMicros));
            }
        }

        private LLRPMessage report(List<SimTag> tags, long wallMicros) {
            RO_ACCESS_REPORT r = new RO_ACCESS_REPORT();
            for (SimTag t : tags) r.addToTagReportDataList(tagData(t, wallMicros));
            return own(r);
        }

        private TagReportData tagData(SimTag t, long wallMicros) {
            TagReportData d = new TagReportData();
            int bits = t.epcHex().length() * 4;
            if (bits == 96) {
                EPC_96 e = new EPC_96();
                e.setEPC(new Integer96_HEX(t.epcHex(), 16));
                d.setEPCParameter(e);
            } else {
                EPCData e = new EPCData();
                e.setEPC(new BitArray_HEX(t.epcHex()));
                d.setEPCParameter(e);
            }
            if (selector == null || on(selector.getEnableAntennaID())) {
                AntennaID a = new AntennaID();
                a.setAntennaID(new UnsignedShort(t.antenna()));
                d.setAntennaID(a);
            }
            if (selector == null || on(selector.getEnablePeakRSSI())) {
                PeakRSSI p = new PeakRSSI();
                p.setPeakRSSI(new SignedByte(rssi(t)));
                d.setPeakRSSI(p);
            }
            if (selector == null || on(selector.getEnableFirstSeenTimestamp())) {
                FirstSeenTimestampUTC f = new FirstSeenTimestampUTC();
                f.setMicroseconds(new UnsignedLong_DATETIME(wallMicros));
                d.setFirstSeenTimestampUTC(f);
            }
            if (selector == null || on(selector.getEnableLastSeenTimestamp())) {
                LastSeenTimestampUTC l = new LastSeenTimestampUTC();
                l.setMicroseconds(new UnsignedLong_DATETIME(wallMicros));
                d.setLastSeenTimestampUTC(l);
            }
            if (pcBitsRequested()) {
                C1G2_PC pc = new C1G2_PC();
                int words = Math.min(31, bits / 16);
                pc.setPC_Bits(new UnsignedShort(words << 11));
                d.addToAirProtocolTagDataList(pc);
            }
            return d;
        }

        private boolean pcBitsRequested() {
            if (selector == null || selector.getAirProtocolEPCMemorySelectorList() == null) return false;
            for (AirProtocolEPCMemorySelector s : selector.getAirProtocolEPCMemorySelectorList()) {
                if (s instanceof C1G2EPCMemorySelector c && on(c.getEnablePCBits())) return true;
            }
            return false;
        }

        private LLRPMessage roSpecEvent(int type, long wallMicros) {
            ROSpecEvent e = new ROSpecEvent();
            e.setEventType(new ROSpecEventType(type));
            e.setROSpecID(new UnsignedInteger(id));
            e.setPreemptingROSpecID(new UnsignedInteger(0));
            ReaderEventNotificationData d = eventData(wallMicros);
            d.setROSpecEvent(e);
            return notification(d);
        }
    }

    /** A deterministic peak RSSI per tag and antenna, between -75 and -40 dBm. */
    static int rssi(SimTag t) {
        return -40 - Math.floorMod((t.epcHex() + "/" + t.antenna()).hashCode(), 36);
    }

    private static boolean on(Bit b) {
        return b != null && b.toBoolean();
    }

    // ---- helpers ----

    private ReaderEventNotificationData eventData(long wallMicros) {
        ReaderEventNotificationData d = new ReaderEventNotificationData();
        UTCTimestamp ts = new UTCTimestamp();
        ts.setMicroseconds(new UnsignedLong_DATETIME(wallMicros));
        d.setTimestamp(ts);
        return d;
    }

    private LLRPMessage notification(ReaderEventNotificationData d) {
        READER_EVENT_NOTIFICATION n = new READER_EVENT_NOTIFICATION();
        n.setReaderEventNotificationData(d);
        return own(n);
    }

    private LLRPMessage own(LLRPMessage m) {
        m.setMessageID(new UnsignedInteger(nextOwnId++));
        return m;
    }

    static LLRPStatus success() {
        return status(StatusCode.M_Success, "");
    }

    static LLRPStatus status(int code, String description) {
        LLRPStatus s = new LLRPStatus();
        s.setStatusCode(new StatusCode(code));
        s.setErrorDescription(new UTF8String_UTF_8(description));
        return s;
    }

    static ERROR_MESSAGE error(int code, String description) {
        ERROR_MESSAGE e = new ERROR_MESSAGE();
        e.setLLRPStatus(status(code, description));
        e.setMessageID(new UnsignedInteger(0));
        return e;
    }
}

package org.autoid.pose.adapter.reader.llrp;

import org.llrp.ltk.generated.enumerations.AISpecStopTriggerType;
import org.llrp.ltk.generated.enumerations.AirProtocols;
import org.llrp.ltk.generated.enumerations.GetReaderCapabilitiesRequestedData;
import org.llrp.ltk.generated.enumerations.KeepaliveTriggerType;
import org.llrp.ltk.generated.enumerations.NotificationEventType;
import org.llrp.ltk.generated.enumerations.ROReportTriggerType;
import org.llrp.ltk.generated.enumerations.ROSpecStartTriggerType;
import org.llrp.ltk.generated.enumerations.ROSpecState;
import org.llrp.ltk.generated.enumerations.ROSpecStopTriggerType;
import org.llrp.ltk.generated.messages.ADD_ROSPEC;
import org.llrp.ltk.generated.messages.ADD_ROSPEC_RESPONSE;
import org.llrp.ltk.generated.messages.CLOSE_CONNECTION_RESPONSE;
import org.llrp.ltk.generated.messages.DELETE_ROSPEC;
import org.llrp.ltk.generated.messages.DELETE_ROSPEC_RESPONSE;
import org.llrp.ltk.generated.messages.ENABLE_ROSPEC;
import org.llrp.ltk.generated.messages.ENABLE_ROSPEC_RESPONSE;
import org.llrp.ltk.generated.messages.ERROR_MESSAGE;
import org.llrp.ltk.generated.messages.GET_READER_CAPABILITIES;
import org.llrp.ltk.generated.messages.GET_READER_CAPABILITIES_RESPONSE;
import org.llrp.ltk.generated.messages.SET_READER_CONFIG;
import org.llrp.ltk.generated.messages.SET_READER_CONFIG_RESPONSE;
import org.llrp.ltk.generated.messages.START_ROSPEC_RESPONSE;
import org.llrp.ltk.generated.messages.STOP_ROSPEC_RESPONSE;
import org.llrp.ltk.generated.parameters.AISpec;
import org.llrp.ltk.generated.parameters.AISpecStopTrigger;
import org.llrp.ltk.generated.parameters.C1G2EPCMemorySelector;
import org.llrp.ltk.generated.parameters.EventNotificationState;
import org.llrp.ltk.generated.parameters.InventoryParameterSpec;
import org.llrp.ltk.generated.parameters.KeepaliveSpec;
import org.llrp.ltk.generated.parameters.LLRPStatus;
import org.llrp.ltk.generated.parameters.PeriodicTriggerValue;
import org.llrp.ltk.generated.parameters.ROBoundarySpec;
import org.llrp.ltk.generated.parameters.ROReportSpec;
import org.llrp.ltk.generated.parameters.ROSpec;
import org.llrp.ltk.generated.parameters.ROSpecStartTrigger;
import org.llrp.ltk.generated.parameters.ROSpecStopTrigger;
import org.llrp.ltk.generated.parameters.ReaderEventNotificationSpec;
import org.llrp.ltk.generated.parameters.TagReportContentSelector;
import org.llrp.ltk.generated.enumerations.StatusCode;
import org.llrp.ltk.types.Bit;
import org.llrp.ltk.types.LLRPMessage;
import org.llrp.ltk.types.UnsignedByte;
import org.llrp.ltk.types.UnsignedInteger;
import org.llrp.ltk.types.UnsignedShort;
import org.llrp.ltk.types.UnsignedShortArray;

import java.util.Optional;

/**
 * The requests the driver sends, built from its {@link LlrpReaderConfig} with the LLRP
 * Toolkit's message classes (LLRP 1.0.1 §10–§16), and the status of any response. Pure.
 */
public final class LlrpMessages {
    /** The driver's one ROSpec. */
    public static final int ROSPEC_ID = 1;
    static final int INVENTORY_PARAMETER_SPEC_ID = 1;

    private LlrpMessages() {}

    public static GET_READER_CAPABILITIES getCapabilities() {
        GET_READER_CAPABILITIES m = new GET_READER_CAPABILITIES();
        m.setRequestedData(new GetReaderCapabilitiesRequestedData(GetReaderCapabilitiesRequestedData.All));
        return m;
    }

    /**
     * Factory defaults first (when configured), then the keepalive the driver watches, and
     * ROSpec events on (the end of each periodic round).
     */
    public static SET_READER_CONFIG setReaderConfig(LlrpReaderConfig c) {
        SET_READER_CONFIG m = new SET_READER_CONFIG();
        m.setResetToFactoryDefault(new Bit(c.resetToFactoryDefault()));
        KeepaliveSpec k = new KeepaliveSpec();
        k.setKeepaliveTriggerType(new KeepaliveTriggerType(KeepaliveTriggerType.Periodic));
        k.setPeriodicTriggerValue(new UnsignedInteger(c.keepalive().toMillis()));
        m.setKeepaliveSpec(k);
        ReaderEventNotificationSpec events = new ReaderEventNotificationSpec();
        EventNotificationState roSpecEvents = new EventNotificationState();
        roSpecEvents.setEventType(new NotificationEventType(NotificationEventType.ROSpec_Event));
        roSpecEvents.setNotificationState(new Bit(true));
        events.addToEventNotificationStateList(roSpecEvents);
        m.setReaderEventNotificationSpec(events);
        return m;
    }

    /** ROSpec ID 0 means all ROSpecs (§10.1.7). */
    public static DELETE_ROSPEC deleteRoSpec(int id) {
        DELETE_ROSPEC m = new DELETE_ROSPEC();
        m.setROSpecID(new UnsignedInteger(id));
        return m;
    }

    public static ENABLE_ROSPEC enableRoSpec(int id) {
        ENABLE_ROSPEC m = new ENABLE_ROSPEC();
        m.setROSpecID(new UnsignedInteger(id));
        return m;
    }

    public static ADD_ROSPEC addRoSpec(LlrpReaderConfig c) {
        ROSpec spec = new ROSpec();
        spec.setROSpecID(new UnsignedInteger(ROSPEC_ID));
        spec.setPriority(new UnsignedByte(0));
        spec.setCurrentState(new ROSpecState(ROSpecState.Disabled));

        ROBoundarySpec boundary = new ROBoundarySpec();
        ROSpecStartTrigger start = new ROSpecStartTrigger();
        ROSpecStopTrigger stop = new ROSpecStopTrigger();
        AISpecStopTrigger aiStop = new AISpecStopTrigger();
        ROReportSpec report = new ROReportSpec();
        if (c.mode() == LlrpReaderConfig.Mode.CONTINUOUS) {
            start.setROSpecStartTriggerType(new ROSpecStartTriggerType(ROSpecStartTriggerType.Immediate));
            stop.setROSpecStopTriggerType(new ROSpecStopTriggerType(ROSpecStopTriggerType.Null));
            stop.setDurationTriggerValue(new UnsignedInteger(0));
            aiStop.setAISpecStopTriggerType(new AISpecStopTriggerType(AISpecStopTriggerType.Null));
            aiStop.setDurationTrigger(new UnsignedInteger(0));
            report.setROReportTrigger(new ROReportTriggerType(ROReportTriggerType.Upon_N_Tags_Or_End_Of_AISpec));
            report.setN(new UnsignedShort(1));
        } else {
            long period = c.period().toMillis();
            start.setROSpecStartTriggerType(new ROSpecStartTriggerType(ROSpecStartTriggerType.Periodic));
            PeriodicTriggerValue p = new PeriodicTriggerValue();
            p.setOffset(new UnsignedInteger(0));
            p.setPeriod(new UnsignedInteger(period));
            start.setPeriodicTriggerValue(p);
            // each round inventories for most of the period, leaving time for its report
            long round = Math.max(1, period * 4 / 5);
            stop.setROSpecStopTriggerType(new ROSpecStopTriggerType(ROSpecStopTriggerType.Duration));
            stop.setDurationTriggerValue(new UnsignedInteger(round));
            aiStop.setAISpecStopTriggerType(new AISpecStopTriggerType(AISpecStopTriggerType.Null));
            aiStop.setDurationTrigger(new UnsignedInteger(0));
            report.setROReportTrigger(new ROReportTriggerType(ROReportTriggerType.Upon_N_Tags_Or_End_Of_ROSpec));
            report.setN(new UnsignedShort(0));
        }
        boundary.setROSpecStartTrigger(start);
        boundary.setROSpecStopTrigger(stop);
        spec.setROBoundarySpec(boundary);

        AISpec ai = new AISpec();
        UnsignedShortArray ants = new UnsignedShortArray();
        for (int a : c.antennas()) ants.add(new UnsignedShort(a));
        ai.setAntennaIDs(ants);
        ai.setAISpecStopTrigger(aiStop);
        InventoryParameterSpec inv = new InventoryParameterSpec();
        inv.setInventoryParameterSpecID(new UnsignedShort(INVENTORY_PARAMETER_SPEC_ID));
        inv.setProtocolID(new AirProtocols(AirProtocols.EPCGlobalClass1Gen2));
        ai.addToInventoryParameterSpecList(inv);
        spec.addToSpecParameterList(ai);

        TagReportContentSelector sel = new TagReportContentSelector();
        sel.setEnableROSpecID(new Bit(false));
        sel.setEnableSpecIndex(new Bit(false));
        sel.setEnableInventoryParameterSpecID(new Bit(false));
        sel.setEnableAntennaID(new Bit(true));
        sel.setEnableChannelIndex(new Bit(false));
        sel.setEnablePeakRSSI(new Bit(true));
        sel.setEnableFirstSeenTimestamp(new Bit(true));
        sel.setEnableLastSeenTimestamp(new Bit(true));
        sel.setEnableTagSeenCount(new Bit(false));
        sel.setEnableAccessSpecID(new Bit(false));
        C1G2EPCMemorySelector epcMemory = new C1G2EPCMemorySelector();
        epcMemory.setEnableCRC(new Bit(false));
        epcMemory.setEnablePCBits(new Bit(true)); // the PC word says how long the EPC is (Gen2 §6.3.2.1.2.2)
        sel.addToAirProtocolEPCMemorySelectorList(epcMemory);
        report.setTagReportContentSelector(sel);
        spec.setROReportSpec(report);

        ADD_ROSPEC m = new ADD_ROSPEC();
        m.setROSpec(spec);
        return m;
    }

    /** The {@code LLRPStatus} of a response or {@code ERROR_MESSAGE}; empty for other messages. */
    public static Optional<LLRPStatus> status(LLRPMessage m) {
        LLRPStatus s = null;
        if (m instanceof GET_READER_CAPABILITIES_RESPONSE r) s = r.getLLRPStatus();
        else if (m instanceof SET_READER_CONFIG_RESPONSE r) s = r.getLLRPStatus();
        else if (m instanceof ADD_ROSPEC_RESPONSE r) s = r.getLLRPStatus();
        else if (m instanceof DELETE_ROSPEC_RESPONSE r) s = r.getLLRPStatus();
        else if (m instanceof ENABLE_ROSPEC_RESPONSE r) s = r.getLLRPStatus();
        else if (m instanceof START_ROSPEC_RESPONSE r) s = r.getLLRPStatus();
        else if (m instanceof STOP_ROSPEC_RESPONSE r) s = r.getLLRPStatus();
        else if (m instanceof CLOSE_CONNECTION_RESPONSE r) s = r.getLLRPStatus();
        else if (m instanceof ERROR_MESSAGE r) s = r.getLLRPStatus();
        return Optional.ofNullable(s);
    }

    public static boolean isSuccess(LLRPStatus s) {
        return s.getStatusCode() != null && s.getStatusCode().intValue() == StatusCode.M_Success;
    }

    public static String statusName(LLRPStatus s) {
        if (s.getStatusCode() == null) return "no status code";
        return s.getStatusCode().toString();
    }

    public static String description(LLRPStatus s) {
        return s.getErrorDescription() == null ? "" : s.getErrorDescription().toString();
    }

    /** Throws unless {@code response} carries {@code M_Success}. */
    public static void requireSuccess(String request, LLRPMessage response) throws LlrpStatusException {
        Optional<LLRPStatus> s = status(response);
        if (s.isEmpty()) throw new LlrpStatusException(request, "no LLRPStatus in " + response.getName(), "");
        if (!isSuccess(s.get())) throw new LlrpStatusException(request, statusName(s.get()), description(s.get()));
    }
}

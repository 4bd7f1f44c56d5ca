package org.autoid.pose.station;

import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import org.autoid.pose.core.geometry.Pose;

import java.io.Closeable;
import java.io.IOException;
import java.io.Writer;
import java.time.Instant;
import java.time.format.DateTimeFormatter;
import java.util.List;

/**
 * Writes each pose as an EPCIS 2.0 JSON-LD {@code ObjectEvent} (autoid.md, "Where a pose goes
 * next"), one event per line (JSON lines): every line is a complete event with its own
 * {@code @context}, so the file can be appended to and read while the station runs, and a line
 * cut by a crash loses one event, not the document. {@link #document} wraps lines into an
 * {@code EPCISDocument} for a capture interface that wants one.
 *
 * <pre>
 * {"@context":["https://ref.gs1.org/standards/epcis/2.0.0/epcis-context.jsonld",{"pose":"https://example.org/pose-station/"}],
 *  "type":"ObjectEvent","eventTime":"2026-12-14T19:30:00.123Z","eventTimeZoneOffset":"+00:00",
 *  "epcList":["urn:epc:id:gid:95100000.12345.1"],"action":"OBSERVE","bizStep":"inspecting",
 *  "readPoint":{"id":"urn:epc:id:sgln:0614141.00001.0"},
 *  "pose:position":{"x":0.06,"y":0.02,"z":0.025},"pose:yawDeg":33.0,"pose:sideUp":1,"pose:sideDown":2,
 *  "pose:quaternion":{"w":..,"x":..,"y":..,"z":..},"pose:quality":0.93,"pose:frameSeq":17}
 * </pre>
 * Positions in metres in the station's world frame (geometry.md). Only {@code ok} poses are written.
 */
public final class EpcisWriter implements StationListener, Closeable {
    public static final String EPCIS_CONTEXT = "https://ref.gs1.org/standards/epcis/2.0.0/epcis-context.jsonld";
    public static final String POSE_NS = "https://example.org/pose-station/";
    public static final String DEFAULT_READ_POINT = "urn:epc:id:sgln:0614141.00001.0";

    private static final ObjectMapper MAPPER = new ObjectMapper();
    private final Writer out;
    private final String readPoint;
    private final String bizStep;
    private final double moduleTolerance;
    private IOException failure;
    private long written;

    /**
     * @param bizStep         e.g. {@code inspecting}; null leaves it out
     * @param moduleTolerance the station's ({@link StationConfig#moduleTolerance()}), which {@code pose:quality} is scored against
     */
    public EpcisWriter(Writer out, String readPoint, String bizStep, double moduleTolerance) {
        this.out = out;
        this.readPoint = readPoint;
        this.bizStep = bizStep;
        this.moduleTolerance = moduleTolerance;
    }

    @Override
    public synchronized void onEvent(StationEvent e) {
        if (!(e instanceof FrameEvent f) || failure != null) return;
        for (TagResult r : f.results()) {
            if (r.status() != TagResult.Status.OK) continue;
            try {
                out.write(MAPPER.writeValueAsString(objectEvent(r, f.frame(), readPoint, bizStep, moduleTolerance)));
                out.write('\n');
                out.flush();
                written++;
            } catch (IOException ex) {
                failure = ex;
            }
        }
    }

    /** The first write error, if any (writing stops after it). */
    public synchronized IOException failure() {
        return failure;
    }

    public synchronized long written() {
        return written;
    }

    public static ObjectNode objectEvent(TagResult r, FrameInfo frame, String readPoint, String bizStep,
                                         double moduleTolerance) {
        ObjectNode o = MAPPER.createObjectNode();
        ArrayNode ctx = o.putArray("@context");
        ctx.add(EPCIS_CONTEXT);
        ctx.addObject().put("pose", POSE_NS);
        o.put("type", "ObjectEvent");
        Instant t = frame.time();
        o.put("eventTime", DateTimeFormatter.ISO_INSTANT.format(t));
        o.put("eventTimeZoneOffset", "+00:00"); // eventTime is written in UTC
        o.putArray("epcList").add(r.epcText());
        o.put("action", "OBSERVE");
        if (bizStep != null) o.put("bizStep", bizStep);
        o.putObject("readPoint").put("id", readPoint);
        Pose p = r.pose().estimate().pose();
        ObjectNode pos = o.putObject("pose:position");
        pos.put("x", p.centre().x());
        pos.put("y", p.centre().y());
        pos.put("z", p.centre().z());
        o.put("pose:yawDeg", p.yawDeg());
        o.put("pose:sideUp", p.sideUp().number);
        o.put("pose:sideDown", p.sideDown().number);
        double[] q = p.rotation().quaternion();
        ObjectNode qn = o.putObject("pose:quaternion");
        qn.put("w", q[0]);
        qn.put("x", q[1]);
        qn.put("y", q[2]);
        qn.put("z", q[3]);
        o.put("pose:quality", r.pose().quality(moduleTolerance));
        o.put("pose:frameSeq", frame.seq());
        return o;
    }

    /** An EPCISDocument holding {@code events} (as written by this class, one per line). */
    public static ObjectNode document(List<ObjectNode> events, Instant created) {
        ObjectNode d = MAPPER.createObjectNode();
        ArrayNode ctx = d.putArray("@context");
        ctx.add(EPCIS_CONTEXT);
        ctx.addObject().put("pose", POSE_NS);
        d.put("type", "EPCISDocument");
        d.put("schemaVersion", "2.0");
        d.put("creationDate", DateTimeFormatter.ISO_INSTANT.format(created));
        ArrayNode list = d.putObject("epcisBody").putArray("eventList");
        for (ObjectNode e : events) {
            ObjectNode c = e.deepCopy();
            c.remove("@context");
            list.add(c);
        }
        return d;
    }

    @Override
    public synchronized void close() throws IOException {
        out.flush();
    }
}

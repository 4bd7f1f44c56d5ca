package org.autoid.pose.site;

import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ObjectNode;
import org.autoid.pose.core.site.Observation;
import org.autoid.pose.core.site.SitePose;
import org.autoid.pose.core.site.SiteTransform;

import java.nio.charset.StandardCharsets;
import java.time.Instant;
import java.time.format.DateTimeParseException;

/**
 * The site's message payloads (issue 14; the keys are an interface): what a station publishes on
 * {@code events}, {@code tags} and {@code status}, what the aggregator publishes on
 * {@code objects/{epc}}, and the aggregator's checks of what it receives.
 */
public final class SiteMessages {
    /** Larger payloads are refused unread (a frame outcome is under 1 kB). */
    public static final int MAX_PAYLOAD = 64 * 1024;

    static final ObjectMapper MAPPER = new ObjectMapper();

    private SiteMessages() {}

    /** An empty JSON object (for report lines). */
    public static ObjectNode newObject() {
        return MAPPER.createObjectNode();
    }

    /** The station's JSON line plus {@code station}, {@code seq}, {@code site_x_m}, {@code site_y_m}, {@code site_yaw_deg} (null without a pose). */
    public static ObjectNode event(ObjectNode line, String station, long seq, SiteTransform t) {
        ObjectNode o = line.deepCopy();
        o.put("station", station);
        o.put("seq", seq);
        JsonNode x = o.get("x_m"), y = o.get("y_m"), yaw = o.get("yaw_deg");
        if (x != null && x.isNumber() && y != null && y.isNumber()) {
            double[] s = t.toSite(x.asDouble(), y.asDouble());
            o.put("site_x_m", s[0]);
            o.put("site_y_m", s[1]);
        } else {
            o.putNull("site_x_m");
            o.putNull("site_y_m");
        }
        if (yaw != null && yaw.isNumber()) o.put("site_yaw_deg", t.toSiteYaw(yaw.asDouble()));
        else o.putNull("site_yaw_deg");
        return o;
    }

    /** An arrival or departure: the {@code reader} command's line ({@code event}, {@code epc}, {@code antenna}, {@code time}) plus {@code station}, {@code seq}. */
    public static ObjectNode tag(String event, String epcHex, int antenna, Instant time, String station, long seq) {
        ObjectNode n = MAPPER.createObjectNode();
        n.put("event", event);
        n.put("epc", epcHex);
        n.put("antenna", antenna);
        n.put("time", time.toString());
        n.put("station", station);
        n.put("seq", seq);
        return n;
    }

    /**
     * {@code {"station","state","time"}} plus {@code overflowed} (messages the station's queue had to
     * drop so far) and the station's {@code site_x_m}, {@code site_y_m}, {@code site_yaw_deg} (its
     * {@code --site-pose}, for a floor plan).
     */
    public static ObjectNode status(String station, String state, Instant time, long overflowed, SiteTransform pose) {
        ObjectNode n = MAPPER.createObjectNode();
        n.put("station", station);
        n.put("state", state);
        n.put("time", time.toString());
        n.put("overflowed", overflowed);
        n.put("site_x_m", pose.x());
        n.put("site_y_m", pose.y());
        n.put("site_yaw_deg", pose.yawDeg());
        return n;
    }

    /** The station's site pose from its status, or null when it does not say. */
    public static SiteTransform statusPose(ObjectNode n) {
        JsonNode x = n.get("site_x_m"), y = n.get("site_y_m"), yaw = n.get("site_yaw_deg");
        if (x == null || y == null || yaw == null || !x.isNumber() || !y.isNumber() || !yaw.isNumber()) return null;
        try {
            return new SiteTransform(x.asDouble(), y.asDouble(), yaw.asDouble());
        } catch (IllegalArgumentException e) {
            return null;
        }
    }

    /** {@code epc}, {@code site_x_m}, {@code site_y_m}, {@code z_m}, {@code site_yaw_deg}, {@code side_up}, {@code time}, {@code seen_by}. */
    public static ObjectNode object(SitePose p) {
        ObjectNode n = MAPPER.createObjectNode();
        n.put("epc", p.epc());
        n.put("site_x_m", round(p.x(), 1e6));
        n.put("site_y_m", round(p.y(), 1e6));
        n.put("z_m", round(p.z(), 1e6));
        n.put("site_yaw_deg", round(p.yawDeg(), 1e4));
        n.put("side_up", p.sideUp());
        n.put("time", Instant.ofEpochMilli(p.timeMs()).toString());
        var a = n.putArray("seen_by");
        p.seenBy().forEach(a::add);
        return n;
    }

    private static double round(double v, double scale) {
        return Math.round(v * scale) / scale;
    }

    public static byte[] bytes(JsonNode n) {
        try {
            return MAPPER.writeValueAsBytes(n);
        } catch (JsonProcessingException e) {
            throw new IllegalStateException(e);
        }
    }

    public static String text(JsonNode n) {
        return new String(bytes(n), StandardCharsets.UTF_8);
    }

    /** A payload that is not a message of the site; {@code reason} names what is wrong. */
    public static final class Garbage extends Exception {
        public Garbage(String reason) {
            super(reason, null, false, false);
        }
    }

    /** The payload as a JSON object of at most {@link #MAX_PAYLOAD} bytes. */
    public static ObjectNode parse(byte[] payload) throws Garbage {
        if (payload.length > MAX_PAYLOAD) throw new Garbage("payload of " + payload.length + " bytes (more than " + MAX_PAYLOAD + ")");
        JsonNode n;
        try {
            n = MAPPER.readTree(payload);
        } catch (java.io.IOException e) {
            throw new Garbage("not JSON: " + firstLine(e.getMessage()));
        }
        if (n == null || !n.isObject()) throw new Garbage("not a JSON object");
        return (ObjectNode) n;
    }

    /** {@code seq}: a whole number. */
    public static long seq(ObjectNode n) throws Garbage {
        JsonNode s = n.get("seq");
        if (s == null || !s.canConvertToLong() || !s.isIntegralNumber()) throw new Garbage("no whole-number 'seq'");
        return s.asLong();
    }

    /** {@code station} must match the topic's station. */
    public static void checkStation(ObjectNode n, String topicStation) throws Garbage {
        JsonNode s = n.get("station");
        if (s == null || !s.isTextual()) throw new Garbage("no 'station'");
        if (!s.asText().equals(topicStation)) throw new Garbage("'station' is " + s.asText() + " on station " + topicStation + "'s topic");
    }

    public static Instant time(ObjectNode n) throws Garbage {
        JsonNode t = n.get("time");
        if (t == null || !t.isTextual()) throw new Garbage("no 'time'");
        try {
            return Instant.parse(t.asText());
        } catch (DateTimeParseException e) {
            throw new Garbage("'time' is not an ISO instant: " + t.asText());
        }
    }

    /** An {@code ok} event as an observation in site coordinates. */
    public static Observation observation(ObjectNode n, String station, Instant time) throws Garbage {
        JsonNode epc = n.get("epc");
        if (epc == null || !epc.isTextual() || epc.asText().isEmpty()) throw new Garbage("ok event without 'epc'");
        double x = num(n, "site_x_m"), y = num(n, "site_y_m"), z = num(n, "z_m"), yaw = num(n, "site_yaw_deg");
        JsonNode side = n.get("side_up");
        if (side == null || !side.isIntegralNumber() || side.asInt() < 1 || side.asInt() > 6) throw new Garbage("ok event without 'side_up' 1..6");
        JsonNode q = n.get("quality");
        double quality = q != null && q.isNumber() ? q.asDouble() : 0;
        return new Observation(station, epc.asText(), x, y, z, yaw, side.asInt(), quality, time.toEpochMilli());
    }

    private static double num(ObjectNode n, String key) throws Garbage {
        JsonNode v = n.get(key);
        if (v == null || !v.isNumber() || !Double.isFinite(v.asDouble())) throw new Garbage("ok event without a number '" + key + "'");
        return v.asDouble();
    }

    private static String firstLine(String s) {
        if (s == null) return "";
        int i = s.indexOf('\n');
        return i < 0 ? s : s.substring(0, i);
    }
}

package org.autoid.pose.site;

import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import org.autoid.pose.core.site.SitePose;
import org.autoid.pose.station.EpcisWriter;

import java.io.IOException;
import java.io.Writer;
import java.time.Instant;
import java.time.format.DateTimeFormatter;

/**
 * The site's poses as EPCIS 2.0 JSON-LD {@code ObjectEvent}s, one per line, like the station's
 * {@link EpcisWriter} but in site coordinates: {@code readPoint} the station that saw the object
 * (the best quality one when several were fused), {@code bizLocation} the site; both as URNs
 * {@code urn:pose:site:{site}} and {@code urn:pose:site:{site}:station:{station}} (a deployment
 * with GLNs would map them to SGLNs).
 */
public final class SiteEpcis {
    private final Writer out;
    private final String site;
    private IOException failure;
    private long written;

    public SiteEpcis(Writer out, String site) {
        this.out = out;
        this.site = site;
    }

    public static String siteUrn(String site) {
        return "urn:pose:site:" + site;
    }

    public static String stationUrn(String site, String station) {
        return siteUrn(site) + ":station:" + station;
    }

    public static ObjectNode objectEvent(SitePose p, String site) {
        ObjectNode o = SiteMessages.MAPPER.createObjectNode();
        ArrayNode ctx = o.putArray("@context");
        ctx.add(EpcisWriter.EPCIS_CONTEXT);
        ctx.addObject().put("pose", EpcisWriter.POSE_NS);
        o.put("type", "ObjectEvent");
        o.put("eventTime", DateTimeFormatter.ISO_INSTANT.format(Instant.ofEpochMilli(p.timeMs())));
        o.put("eventTimeZoneOffset", "+00:00");
        o.putArray("epcList").add(p.epc());
        o.put("action", "OBSERVE");
        o.putObject("readPoint").put("id", stationUrn(site, p.seenBy().get(0)));
        o.putObject("bizLocation").put("id", siteUrn(site));
        ObjectNode pos = o.putObject("pose:sitePosition");
        pos.put("x", p.x());
        pos.put("y", p.y());
        pos.put("z", p.z());
        o.put("pose:siteYawDeg", p.yawDeg());
        o.put("pose:sideUp", p.sideUp());
        o.put("pose:quality", p.quality());
        ArrayNode seen = o.putArray("pose:seenBy");
        p.seenBy().forEach(s -> seen.add(stationUrn(site, s)));
        return o;
    }

    public synchronized void write(SitePose p) {
        if (failure != null) return;
        try {
            out.write(SiteMessages.text(objectEvent(p, site)));
            out.write('\n');
            out.flush();
            written++;
        } catch (IOException e) {
            failure = e;
        }
    }

    public synchronized IOException failure() {
        return failure;
    }

    public synchronized long written() {
        return written;
    }
}

package org.autoid.pose.adapter.mqtt;

import java.util.Optional;
import java.util.regex.Pattern;

/**
 * The site's topic tree (issue 14, exact):
 * <pre>
 * pose/v1/{site}/stations/{station}/status   retained {"station","state","time"}, state online / offline (Last Will)
 * pose/v1/{site}/stations/{station}/events   each frame outcome: the station's JSON line + station, seq, site_x_m, site_y_m, site_yaw_deg; QoS 1
 * pose/v1/{site}/stations/{station}/tags     arrivals and departures (the reader command's lines + station, seq); QoS 1
 * pose/v1/{site}/objects/{epc}               retained: each object's last site pose (the aggregator)
 * </pre>
 * One tree per site, so a broker can serve several sites and a site's subscribers see only theirs.
 */
public final class SiteTopics {
    public static final String ROOT = "pose/v1/";
    private static final Pattern NAME = Pattern.compile("[^/+#\\u0000]{1,128}");

    public enum Kind { STATUS, EVENTS, TAGS }

    /** A parsed station topic. */
    public record StationTopic(String site, String station, Kind kind) {}

    private final String site;

    public SiteTopics(String site) {
        this.site = checkName(site, "--site");
    }

    /** A site or station name: 1..128 characters, no '/', '+', '#'. */
    public static String checkName(String name, String what) {
        if (name == null || !NAME.matcher(name).matches()) {
            throw new IllegalArgumentException(what + " must be 1..128 characters without '/', '+' or '#', was '" + name + "'");
        }
        return name;
    }

    public String site() {
        return site;
    }

    public String status(String station) {
        return stationBase(station) + "/status";
    }

    public String events(String station) {
        return stationBase(station) + "/events";
    }

    public String tags(String station) {
        return stationBase(station) + "/tags";
    }

    public String object(String epc) {
        return ROOT + site + "/objects/" + checkName(epc, "EPC");
    }

    /** Every station's topics of this site. */
    public String allStations() {
        return ROOT + site + "/stations/+/+";
    }

    public String allObjects() {
        return ROOT + site + "/objects/+";
    }

    private String stationBase(String station) {
        return ROOT + site + "/stations/" + checkName(station, "--station-id");
    }

    /** A station topic of this site, or empty (another site, an object topic, anything else). */
    public Optional<StationTopic> parse(String topic) {
        String prefix = ROOT + site + "/stations/";
        if (!topic.startsWith(prefix)) return Optional.empty();
        String rest = topic.substring(prefix.length());
        int slash = rest.indexOf('/');
        if (slash <= 0 || rest.indexOf('/', slash + 1) >= 0) return Optional.empty();
        Kind k = switch (rest.substring(slash + 1)) {
            case "status" -> Kind.STATUS;
            case "events" -> Kind.EVENTS;
            case "tags" -> Kind.TAGS;
            default -> null;
        };
        return k == null ? Optional.empty() : Optional.of(new StationTopic(site, rest.substring(0, slash), k));
    }
}

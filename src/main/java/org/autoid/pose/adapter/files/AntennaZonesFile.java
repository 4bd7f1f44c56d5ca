package org.autoid.pose.adapter.files;

import com.fasterxml.jackson.databind.JsonNode;
import org.autoid.pose.core.track.AntennaZones;
import org.autoid.pose.core.track.Zone;

import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;

/**
 * The {@code --antenna-zones FILE} of issue 13: a JSON object, antenna id (1..4, BRI's ANTS) →
 * the zone of the table it covers, in metres (world frame, geometry.md):
 * <pre>
 * {"1": {"type": "circle", "x": -0.03, "y": 0.0, "radius": 0.11},
 *  "2": {"type": "polygon", "points": [[0.05, -0.11], [0.22, -0.11], [0.22, 0.11], [0.05, 0.11]]}}
 * </pre>
 * Every error names the file, the antenna and the key; nothing is half-read.
 */
public final class AntennaZonesFile {
    private AntennaZonesFile() {}

    public static AntennaZones read(Path file) throws IOException {
        return parse(JsonFiles.read(file, "antenna zones file"), file.toString());
    }

    public static AntennaZones parse(String json, String source) throws IOException {
        JsonNode root = JsonFiles.object(json, source, "antenna zones file must be a JSON object (antenna id → zone)");
        if (root.isEmpty()) throw new IOException(source + ": no antenna zones in the file");
        Map<Integer, Zone> zones = new LinkedHashMap<>();
        List<String> bad = new ArrayList<>();
        for (var e : root.properties()) {
            String where = "antenna '" + e.getKey() + "'";
            int ant;
            try {
                ant = Integer.parseInt(e.getKey().trim());
            } catch (NumberFormatException x) {
                bad.add(where + ": the key must be an antenna number 1..4");
                continue;
            }
            if (ant < 1 || ant > 4) {
                bad.add(where + ": antennas are 1..4 (BRI ANTS)");
                continue;
            }
            try {
                zones.put(ant, zone(e.getValue()));
            } catch (IllegalArgumentException x) {
                bad.add(where + ": " + x.getMessage());
            }
        }
        if (!bad.isEmpty()) throw new IOException(source + ": " + String.join("; ", bad));
        return new AntennaZones(zones);
    }

    private static Zone zone(JsonNode z) {
        if (!z.isObject()) throw new IllegalArgumentException("a zone must be an object with 'type'");
        String type = z.path("type").asText("");
        switch (type) {
            case "circle" -> {
                keys(z, Set.of("type", "x", "y", "radius"));
                return new Zone.Circle(num(z, "x"), num(z, "y"), num(z, "radius"));
            }
            case "polygon" -> {
                keys(z, Set.of("type", "points"));
                JsonNode pts = z.get("points");
                if (pts == null || !pts.isArray()) throw new IllegalArgumentException("'points' must be an array of [x, y] pairs");
                List<double[]> out = new ArrayList<>();
                for (JsonNode p : pts) {
                    if (!p.isArray() || p.size() != 2 || !p.get(0).isNumber() || !p.get(1).isNumber())
                        throw new IllegalArgumentException("'points' must be [x, y] pairs of numbers (metres), found " + p);
                    out.add(new double[] {p.get(0).asDouble(), p.get(1).asDouble()});
                }
                return new Zone.Polygon(out);
            }
            default -> throw new IllegalArgumentException("'type' must be \"circle\" or \"polygon\", was " + (z.has("type") ? z.get("type") : "missing"));
        }
    }

    private static void keys(JsonNode z, Set<String> allowed) {
        for (var it = z.fieldNames(); it.hasNext(); ) {
            String k = it.next();
            if (!allowed.contains(k)) throw new IllegalArgumentException("unknown key '" + k + "' (a " + z.get("type").asText() + " has " + allowed + ")");
        }
    }

    private static double num(JsonNode z, String k) {
        JsonNode v = z.get(k);
        if (v == null) throw new IllegalArgumentException("missing key '" + k + "'");
        if (!v.isNumber()) throw new IllegalArgumentException("'" + k + "' must be a number (metres)");
        return v.asDouble();
    }
}

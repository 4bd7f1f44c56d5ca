package org.autoid.pose.adapter.files;

import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import org.autoid.pose.core.geometry.CameraParams;

import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Iterator;
import java.util.List;
import java.util.Set;

/**
 * The camera JSON file of geometry.md: keys {@code width, height, height_m, fov_x_deg, fov_y_deg,
 * tilt_x_deg, tilt_y_deg, lens_k} and optional {@code cx, cy}. Unknown or missing keys, values of
 * the wrong type and out-of-range values are errors naming the file and the key.
 */
public final class CameraFile {
    private static final List<String> REQUIRED = List.of("width", "height", "height_m", "fov_x_deg", "fov_y_deg", "tilt_x_deg", "tilt_y_deg", "lens_k");
    private static final Set<String> OPTIONAL = Set.of("cx", "cy");

    private CameraFile() {}

    public static CameraParams read(Path file) throws IOException {
        return parse(JsonFiles.read(file, "camera file"), file.toString());
    }

    public static CameraParams parse(String json, String source) throws IOException {
        JsonNode root = JsonFiles.object(json, source, "camera file must be a JSON object");
        List<String> bad = new ArrayList<>();
        for (Iterator<String> it = root.fieldNames(); it.hasNext(); ) {
            String k = it.next();
            if (!REQUIRED.contains(k) && !OPTIONAL.contains(k)) bad.add("unknown key '" + k + "'");
        }
        for (String k : REQUIRED) if (!root.has(k)) bad.add("missing key '" + k + "'");
        for (String k : root.properties().stream().map(java.util.Map.Entry::getKey).toList())
            if (root.get(k).isNull() || !root.get(k).isNumber()) { if (REQUIRED.contains(k) || OPTIONAL.contains(k)) bad.add("'" + k + "' must be a number"); }
        if (root.has("width") && root.get("width").isNumber() && !root.get("width").canConvertToExactIntegral()) bad.add("'width' must be a whole number");
        if (root.has("height") && root.get("height").isNumber() && !root.get("height").canConvertToExactIntegral()) bad.add("'height' must be a whole number");
        if (!bad.isEmpty()) throw new IOException(source + ": " + String.join("; ", bad));
        int w = root.get("width").asInt(), h = root.get("height").asInt();
        try {
            return new CameraParams(w, h, num(root, "height_m"), num(root, "fov_x_deg"), num(root, "fov_y_deg"),
                    num(root, "tilt_x_deg"), num(root, "tilt_y_deg"), num(root, "lens_k"),
                    root.has("cx") ? num(root, "cx") : w / 2.0, root.has("cy") ? num(root, "cy") : h / 2.0);
        } catch (IllegalArgumentException e) {
            throw new IOException(source + ": " + e.getMessage(), e);
        }
    }

    private static double num(JsonNode n, String k) { return n.get(k).asDouble(); }

    public static String toJson(CameraParams p) {
        ObjectNode o = JsonFiles.JSON.createObjectNode();
        o.put("width", p.width()); o.put("height", p.height()); o.put("height_m", p.heightM());
        o.put("fov_x_deg", p.fovXDeg()); o.put("fov_y_deg", p.fovYDeg());
        o.put("tilt_x_deg", p.tiltXDeg()); o.put("tilt_y_deg", p.tiltYDeg()); o.put("lens_k", p.lensK());
        o.put("cx", p.cx()); o.put("cy", p.cy());
        try {
            return JsonFiles.JSON.writerWithDefaultPrettyPrinter().writeValueAsString(o) + "\n";
        } catch (JsonProcessingException e) {
            throw new IllegalStateException(e);
        }
    }

    public static void write(CameraParams p, Path file) throws IOException {
        AtomicFiles.writeString(file, toJson(p));
    }
}

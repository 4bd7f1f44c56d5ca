package org.autoid.pose.app.cli.batch;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;

import java.io.BufferedReader;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.HashMap;
import java.util.Map;

/**
 * Ground truth as JSON lines, one per image: {@code image} (file name), {@code side_up},
 * {@code x_m}, {@code y_m}, {@code yaw_deg} — the keys of the batch output, so a batch output of
 * a trusted run is itself a truth file.
 */
public final class TruthFile {
    public record Truth(int sideUp, double xM, double yM, double yawDeg) {}

    private TruthFile() {}

    public static Map<String, Truth> read(Path file) throws IOException {
        ObjectMapper json = new ObjectMapper();
        Map<String, Truth> out = new HashMap<>();
        try (BufferedReader r = Files.newBufferedReader(file)) {
            String line;
            int n = 0;
            while ((line = r.readLine()) != null) {
                n++;
                if (line.isBlank()) continue;
                try {
                    JsonNode o = json.readTree(line);
                    for (String k : new String[] {"image", "side_up", "x_m", "y_m", "yaw_deg"})
                        if (o.get(k) == null || o.get(k).isNull()) throw new IOException("missing '" + k + "'");
                    out.put(Path.of(o.get("image").asText()).getFileName().toString(),
                            new Truth(o.get("side_up").asInt(), o.get("x_m").asDouble(), o.get("y_m").asDouble(), o.get("yaw_deg").asDouble()));
                } catch (IOException e) {
                    throw new IOException(file + " line " + n + ": " + e.getMessage(), e);
                }
            }
        }
        return out;
    }
}

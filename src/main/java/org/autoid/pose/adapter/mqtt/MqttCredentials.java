package org.autoid.pose.adapter.mqtt;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import java.util.Optional;

/**
 * A user name and password for the broker. Taken from {@code POSE_MQTT_USERNAME} /
 * {@code POSE_MQTT_PASSWORD} or from a file (first line the user name, second the password), so
 * it never stands on a command line (visible in {@code ps}); {@link #toString()} never shows the
 * password, and no log line carries it.
 */
public final class MqttCredentials {
    public static final String ENV_USER = "POSE_MQTT_USERNAME", ENV_PASSWORD = "POSE_MQTT_PASSWORD";

    private final String username;
    private final byte[] password;

    public MqttCredentials(String username, byte[] password) {
        if (username == null || username.isEmpty()) throw new IllegalArgumentException("MQTT user name is empty");
        this.username = username;
        this.password = password == null ? null : password.clone();
    }

    public String username() {
        return username;
    }

    /** The password's bytes (UTF-8), or null for none. */
    public byte[] password() {
        return password == null ? null : password.clone();
    }

    /** From the environment, when {@code POSE_MQTT_USERNAME} is set. */
    public static Optional<MqttCredentials> fromEnvironment(Map<String, String> env) {
        String u = env.get(ENV_USER);
        if (u == null || u.isEmpty()) return Optional.empty();
        String p = env.get(ENV_PASSWORD);
        return Optional.of(new MqttCredentials(u, p == null ? null : p.getBytes(StandardCharsets.UTF_8)));
    }

    /** From a file: line 1 the user name, line 2 the password (may be absent). */
    public static MqttCredentials fromFile(Path file) throws IOException {
        List<String> lines;
        try {
            lines = Files.readAllLines(file, StandardCharsets.UTF_8);
        } catch (IOException e) {
            throw new IOException("cannot read --mqtt-credentials " + file + ": " + e.getMessage(), e);
        }
        if (lines.isEmpty() || lines.get(0).isBlank()) {
            throw new IOException("--mqtt-credentials " + file + ": line 1 must be the user name (line 2 the password)");
        }
        String pw = lines.size() > 1 ? lines.get(1) : null;
        return new MqttCredentials(lines.get(0).trim(), pw == null ? null : pw.getBytes(StandardCharsets.UTF_8));
    }

    @Override
    public String toString() {
        return "user " + username + (password != null ? " (password given)" : "");
    }
}

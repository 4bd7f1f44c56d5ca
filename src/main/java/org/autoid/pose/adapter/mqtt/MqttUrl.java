package org.autoid.pose.adapter.mqtt;

import java.net.URI;
import java.net.URISyntaxException;

/** A broker address: {@code tcp://host:port} (default port 1883) or {@code ssl://host:port} (8883). */
public record MqttUrl(String host, int port, boolean tls) {
    public static MqttUrl parse(String text) {
        URI u;
        try {
            u = new URI(text);
        } catch (URISyntaxException e) {
            throw new IllegalArgumentException("--mqtt must be tcp://host:port or ssl://host:port, was '" + text + "'");
        }
        String scheme = u.getScheme() == null ? "" : u.getScheme().toLowerCase(java.util.Locale.ROOT);
        boolean tls = switch (scheme) {
            case "tcp", "mqtt" -> false;
            case "ssl", "mqtts", "tls" -> true;
            default -> throw new IllegalArgumentException("--mqtt must be tcp://host:port or ssl://host:port, was '" + text + "'");
        };
        if (u.getHost() == null || u.getHost().isEmpty()) throw new IllegalArgumentException("--mqtt has no host: '" + text + "'");
        return new MqttUrl(u.getHost(), u.getPort() > 0 ? u.getPort() : tls ? 8883 : 1883, tls);
    }

    @Override
    public String toString() {
        return (tls ? "ssl://" : "tcp://") + host + ":" + port;
    }
}

package org.autoid.pose.app.cli.options;

import org.autoid.pose.adapter.mqtt.MqttCredentials;
import org.autoid.pose.adapter.mqtt.MqttLink;
import org.autoid.pose.adapter.mqtt.MqttUrl;
import org.autoid.pose.adapter.mqtt.SiteTopics;
import picocli.CommandLine.Option;

import java.io.IOException;
import java.nio.file.Path;
import java.util.Map;

/**
 * The site's broker connection, shared by {@code station} and {@code site} (issue 14):
 * {@code --mqtt URL}, {@code --site NAME}, {@code --mqtt-credentials FILE} (else
 * {@code POSE_MQTT_USERNAME} / {@code POSE_MQTT_PASSWORD}), {@code --mqtt-version}.
 */
public final class MqttOptions {
    @Option(names = "--mqtt", paramLabel = "URL", description = "MQTT broker of the site: tcp://host:port or ssl://host:port.")
    String mqtt;

    @Option(names = "--site", paramLabel = "NAME", defaultValue = "site", description = "Site name: the topic tree pose/v1/NAME/... (default ${DEFAULT-VALUE}).")
    String site;

    @Option(names = "--mqtt-credentials", paramLabel = "FILE",
            description = "Broker user name (line 1) and password (line 2). Default: POSE_MQTT_USERNAME / POSE_MQTT_PASSWORD, else anonymous.")
    Path credentials;

    @Option(names = "--mqtt-version", paramLabel = "5|3", defaultValue = "5",
            description = "MQTT protocol: 5 (default) or 3 (3.1.1, for brokers without MQTT 5, e.g. the embedded demo broker).")
    int version;

    /** The broker, or null when {@code --mqtt} was not given. */
    public MqttUrl url() {
        return mqtt == null ? null : MqttUrl.parse(mqtt);
    }

    public boolean given() {
        return mqtt != null;
    }

    public String site() {
        return SiteTopics.checkName(site, "--site");
    }

    public MqttLink.Version version() {
        return switch (version) {
            case 5 -> MqttLink.Version.V5;
            case 3 -> MqttLink.Version.V3;
            default -> throw new IllegalArgumentException("--mqtt-version is 5 or 3, not " + version);
        };
    }

    /** From the file when given, else from the environment, else null (anonymous). */
    public MqttCredentials credentials(Map<String, String> env) throws IOException {
        if (credentials != null) return MqttCredentials.fromFile(credentials);
        return MqttCredentials.fromEnvironment(env).orElse(null);
    }
}

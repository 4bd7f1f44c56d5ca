package org.autoid.pose.adapter.mqtt;

import io.moquette.broker.Server;
import io.moquette.broker.config.MemoryConfig;

import java.io.IOException;
import java.net.InetAddress;
import java.net.ServerSocket;
import java.util.Properties;

/**
 * The one-command demo's broker when no {@code --mqtt} is given: Moquette 0.17 in this JVM, on a
 * free loopback port, in memory, anonymous, telemetry off. It speaks MQTT 3.1.1 only, so clients
 * connect to it with {@link MqttLink.Version#V3}. Not for production (docs/site.md).
 */
public final class EmbeddedBroker implements AutoCloseable {
    private final Server server = new Server();
    private final int port;

    private EmbeddedBroker(int port) {
        this.port = port;
    }

    public static EmbeddedBroker start() throws IOException {
        int port;
        try (ServerSocket s = new ServerSocket(0, 1, InetAddress.getLoopbackAddress())) {
            port = s.getLocalPort();
        }
        Properties p = new Properties();
        p.setProperty("host", "127.0.0.1");
        p.setProperty("port", Integer.toString(port));
        p.setProperty("websocket_port", "disabled");
        p.setProperty("allow_anonymous", "true");
        p.setProperty("persistence_enabled", "false");
        p.setProperty("telemetry_enabled", "false"); // Moquette otherwise reports to its authors over the network
        p.setProperty("netty.epoll", "false");
        p.setProperty("session_queue_size", "100000");
        EmbeddedBroker b = new EmbeddedBroker(port);
        b.server.startServer(new MemoryConfig(p));
        return b;
    }

    public MqttUrl url() {
        return new MqttUrl("127.0.0.1", port, false);
    }

    @Override
    public void close() {
        server.stopServer();
    }
}

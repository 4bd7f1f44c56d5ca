package org.autoid.pose.station;

import org.autoid.pose.adapter.net.HostPort;
import org.autoid.pose.adapter.ons.OnsResolver;
import org.autoid.pose.adapter.ons.StaticOnsTable;
import org.autoid.pose.core.autoid.OnsName;

import java.nio.file.Path;
import java.time.Duration;
import java.util.Objects;

/**
 * Where the station resolves EPCs to PML URLs (ONS 1.0.1; paper §5.2 step 2): the table in the
 * jar, a table file, or a DNS server. The ONS root and the DNS timeout default to
 * {@link OnsName#DEFAULT_ROOT} and {@link OnsResolver#DEFAULT_TIMEOUT}, defined there once.
 */
public interface OnsChoice {
    /** The resolver; bad settings are {@link IllegalArgumentException}s, an unreadable table an {@link java.io.UncheckedIOException}. */
    OnsResolver open();

    static OnsChoice embedded() {
        return new Embedded();
    }

    static OnsChoice table(Path file) {
        return new TableFile(file, OnsName.DEFAULT_ROOT);
    }

    /** NAPTR queries to {@code host[:port]} (port 53 by default) under the default root and timeout. */
    static OnsChoice dns(String hostPort) {
        return new DnsServer(hostPort, OnsName.DEFAULT_ROOT, OnsResolver.DEFAULT_TIMEOUT);
    }

    /** The static table embedded in the jar. */
    record Embedded() implements OnsChoice {
        @Override
        public OnsResolver open() {
            return StaticOnsTable.embedded();
        }
    }

    /** A static table file (its names under {@code root}). */
    record TableFile(Path file, String root) implements OnsChoice {
        public TableFile {
            Objects.requireNonNull(file, "file");
            Objects.requireNonNull(root, "root");
        }

        @Override
        public OnsResolver open() {
            return StaticOnsTable.load(file, root);
        }
    }

    /** ONS over DNS: NAPTR queries to {@code server} ({@code host[:port]}) below {@code root}, each waiting at most {@code timeout}. */
    record DnsServer(String server, String root, Duration timeout) implements OnsChoice {
        public DnsServer {
            Objects.requireNonNull(root, "root");
            Objects.requireNonNull(timeout, "timeout");
            if (timeout.isNegative() || timeout.isZero()) throw new IllegalArgumentException("ONS timeout must be positive, was " + timeout);
        }

        @Override
        public OnsResolver open() {
            if (server == null || server.isBlank()) throw new IllegalArgumentException("ONS: give the DNS server as host:port");
            return OnsResolver.dns(HostPort.parse(server, 53).socketAddress(), timeout, root);
        }
    }
}

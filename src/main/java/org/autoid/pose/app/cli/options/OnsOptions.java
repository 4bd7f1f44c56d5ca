package org.autoid.pose.app.cli.options;

import org.autoid.pose.adapter.net.HostPort;
import org.autoid.pose.adapter.ons.OnsResolver;
import org.autoid.pose.core.autoid.OnsName;
import org.autoid.pose.station.OnsChoice;
import picocli.CommandLine.ArgGroup;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;

import java.nio.file.Path;
import java.time.Duration;

/**
 * The ONS: a DNS server ({@code --ons-server}/{@code --server}) or a static table file
 * ({@code --ons-table}/{@code --table}), else the table in the jar; the root domain and the DNS
 * timeout default to the ONS adapter's own ({@link OnsName#DEFAULT_ROOT}, {@link OnsResolver#DEFAULT_TIMEOUT}).
 */
public final class OnsOptions {
    @Spec(Spec.Target.MIXEE) CommandSpec mixee;

    static final class Target {
        @Option(names = {"--ons-server", "--server"}, paramLabel = "HOST[:PORT]", description = "ONS over DNS (NAPTR) at this server (port 53 by default).")
        String server;

        @Option(names = {"--ons-table", "--table"}, paramLabel = "FILE", description = "Static ONS table file (default: the one in the jar).")
        Path table;
    }

    @ArgGroup(exclusive = true)
    Target target;

    @Option(names = {"--ons-root", "--root"}, paramLabel = "DOMAIN", description = "ONS root domain (default ${DEFAULT-VALUE}).")
    String root = OnsName.DEFAULT_ROOT;

    @Option(names = {"--ons-timeout", "--timeout-ms"}, paramLabel = "D", converter = DurationConverter.class,
            description = "DNS timeout per query: a duration (2s) or a number of milliseconds (default ${DEFAULT-VALUE}).")
    Duration timeout = OnsResolver.DEFAULT_TIMEOUT;

    /** The chosen ONS; a bad server address, root or timeout is a usage error. */
    public OnsChoice choice() {
        try {
            String r = OnsName.normalizeRoot(root);
            if (timeout.isNegative() || timeout.isZero()) throw new IllegalArgumentException("--ons-timeout must be positive, was " + timeout.toMillis() + " ms");
            if (target != null && target.server != null) {
                HostPort.parse(target.server, 53);
                return new OnsChoice.DnsServer(target.server, r, timeout);
            }
            if (target != null && target.table != null) return new OnsChoice.TableFile(target.table, r);
            return OnsChoice.embedded();
        } catch (IllegalArgumentException e) {
            throw UsageErrors.of(mixee, e.getMessage());
        }
    }
}

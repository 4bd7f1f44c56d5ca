package org.autoid.pose.app.cli;

import org.autoid.pose.adapter.ons.OnsResolver;
import org.autoid.pose.adapter.ons.StaticOnsTable;
import org.autoid.pose.core.autoid.Epc;
import org.autoid.pose.core.autoid.NaptrSelection;
import org.autoid.pose.core.autoid.OnsName;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;

import java.net.InetSocketAddress;
import java.net.URI;
import java.nio.file.Path;
import java.time.Duration;
import java.util.List;
import java.util.concurrent.Callable;

/** {@code pose ons resolve}: EPC → service URLs through DNS (--server) or a static table. */
@Command(name = "ons", mixinStandardHelpOptions = true,
        description = "Object Name Service (ONS 1.0.1) lookups.",
        subcommands = {OnsCommand.Resolve.class})
public final class OnsCommand implements Callable<Integer> {
    @Spec CommandLine.Model.CommandSpec spec;

    @Override
    public Integer call() {
        spec.commandLine().usage(spec.commandLine().getErr());
        return PoseCommand.EXIT_USAGE;
    }

    @Command(name = "resolve", mixinStandardHelpOptions = true,
            description = "Print the URLs of an EPC's service, best first. Without --server, the static table "
                    + "(--table, or the one embedded in the jar) answers.")
    static final class Resolve implements Callable<Integer> {
        @Spec CommandLine.Model.CommandSpec spec;
        @Parameters(paramLabel = "EPC", description = "hex, H+hex or URI") String epc;
        @Option(names = "--server", paramLabel = "host:port", description = "DNS server to send NAPTR queries to") String server;
        @Option(names = "--root", paramLabel = "DOMAIN", description = "ONS root (default: ${DEFAULT-VALUE})") String root = OnsName.DEFAULT_ROOT;
        @Option(names = "--service", paramLabel = "SERVICE", description = "NAPTR service (default: ${DEFAULT-VALUE})") String service = NaptrSelection.PML_SERVICE;
        @Option(names = "--table", paramLabel = "FILE", description = "static ONS table file") Path table;
        @Option(names = "--timeout-ms", paramLabel = "MS", description = "DNS timeout (default: ${DEFAULT-VALUE})") long timeoutMs = OnsResolver.DEFAULT_TIMEOUT.toMillis();

        @Override
        public Integer call() throws Exception {
            return BadArgument.guard(spec, () -> {
                Epc e = EpcCommand.parseArgument(epc);
                List<URI> urls = resolver().resolve(e, service);
                urls.forEach(spec.commandLine().getOut()::println);
                spec.commandLine().getOut().flush();
                return PoseCommand.EXIT_OK;
            });
        }

        private OnsResolver resolver() {
            if (server != null && table != null) throw new BadArgument("--server and --table exclude each other");
            try {
                OnsName.normalizeRoot(root);
                if (timeoutMs <= 0) throw new IllegalArgumentException("--timeout-ms must be positive");
                if (server != null) {
                    InetSocketAddress address = OnsResolver.parseServer(server);
                    return OnsResolver.dns(address, Duration.ofMillis(timeoutMs), root);
                }
            } catch (IllegalArgumentException ex) {
                throw new BadArgument(ex.getMessage());
            }
            return table != null ? StaticOnsTable.load(table, root) : StaticOnsTable.embedded();
        }
    }
}

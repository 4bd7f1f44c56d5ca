package org.autoid.pose.app.cli;

import org.autoid.pose.adapter.ons.OnsResolver;
import org.autoid.pose.app.cli.options.ExitCodes;
import org.autoid.pose.app.cli.options.OnsOptions;
import org.autoid.pose.app.cli.options.UsageErrors;
import org.autoid.pose.core.autoid.Epc;
import org.autoid.pose.core.autoid.NaptrSelection;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;
import picocli.CommandLine;

import java.net.URI;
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
        throw UsageErrors.of(spec, "give a subcommand: resolve (see pose ons --help)");
    }

    @Command(name = "resolve", mixinStandardHelpOptions = true,
            description = "Print the URLs of an EPC's service, best first. Without --server, the static table "
                    + "(--table, or the one embedded in the jar) answers.")
    static final class Resolve implements Callable<Integer> {
        @Spec CommandLine.Model.CommandSpec spec;
        @Parameters(paramLabel = "EPC", description = "hex, H+hex or URI") String epc;
        @Option(names = "--service", paramLabel = "SERVICE", description = "NAPTR service (default: ${DEFAULT-VALUE})") String service = NaptrSelection.PML_SERVICE;
        @Mixin OnsOptions ons;

        @Override
        public Integer call() throws Exception {
            Epc e = EpcCommand.parseArgument(spec, epc);
            List<URI> urls = resolver().resolve(e, service);
            urls.forEach(spec.commandLine().getOut()::println);
            spec.commandLine().getOut().flush();
            return ExitCodes.OK;
        }

        private OnsResolver resolver() {
            return ons.choice().open();
        }
    }
}

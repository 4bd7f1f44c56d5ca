package org.autoid.pose.app.cli;

import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.SerializationFeature;
import org.autoid.pose.adapter.pml.PmlClient;
import org.autoid.pose.adapter.pml.PmlFiles;
import org.autoid.pose.app.cli.options.ExitCodes;
import org.autoid.pose.app.cli.options.UsageErrors;
import org.autoid.pose.core.autoid.Epc;
import org.autoid.pose.core.autoid.ObjectInfo;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;
import picocli.CommandLine;

import java.io.PrintWriter;
import java.net.URI;
import java.nio.file.Path;
import java.time.Duration;
import java.util.LinkedHashMap;
import java.util.Map;
import java.util.concurrent.Callable;

/** {@code pose pml show}: a PML document's box as the station will use it. */
@Command(name = "pml", mixinStandardHelpOptions = true, description = "Physical Markup Language documents.",
        subcommands = {PmlCommand.Show.class})
public final class PmlCommand implements Callable<Integer> {
    @Spec CommandLine.Model.CommandSpec spec;

    @Override
    public Integer call() {
        throw UsageErrors.of(spec, "give a subcommand: show (see pose pml --help)");
    }

    @Command(name = "show", mixinStandardHelpOptions = true,
            description = "Print a PML's dimensions (metres), marker module and name. Takes a file or an http(s)/file/classpath URL.")
    static final class Show implements Callable<Integer> {
        @Spec CommandLine.Model.CommandSpec spec;
        @Parameters(paramLabel = "URL|FILE") String location;
        @Option(names = "--json", description = "JSON output") boolean json;
        @Option(names = "--timeout-ms", paramLabel = "MS", description = "HTTP request timeout (default: ${DEFAULT-VALUE})")
        long timeoutMs = PmlClient.DEFAULT_REQUEST_TIMEOUT.toMillis();

        @Override
        public Integer call() throws Exception {
            if (timeoutMs <= 0) throw UsageErrors.of(spec, "--timeout-ms must be positive");
            ObjectInfo info = isUrl(location)
                    ? new PmlClient(PmlClient.DEFAULT_CONNECT_TIMEOUT, Duration.ofMillis(timeoutMs),
                            PmlClient.DEFAULT_MAX_BYTES, PmlClient.DEFAULT_MAX_REDIRECTS).load(URI.create(location))
                    : PmlFiles.load(Path.of(location));
            print(info);
            return ExitCodes.OK;
        }

        /** A scheme of two or more letters (so a Windows drive letter stays a path). */
        static boolean isUrl(String s) {
            return s.matches("(?i)[a-z][a-z0-9+.-]+:.*");
        }

        private void print(ObjectInfo info) throws Exception {
            Map<String, Object> out = new LinkedHashMap<>();
            out.put("source", location);
            out.put("name", info.name().orElse(null));
            out.put("epc", info.epc().map(Epc::toPureUri).orElse(null));
            out.put("length_m", info.dimensions().length());
            out.put("width_m", info.dimensions().width());
            out.put("height_m", info.dimensions().height());
            out.put("module_m", info.dimensions().module());
            out.put("module_source", info.explicitModule().isPresent() ? "pml" : "default");
            PrintWriter w = spec.commandLine().getOut();
            if (json) {
                w.println(new ObjectMapper().enable(SerializationFeature.INDENT_OUTPUT).writeValueAsString(out));
            } else {
                w.printf("name:   %s%n", info.name().orElse("(none)"));
                w.printf("EPC:    %s%n", info.epc().map(Epc::toPureUri).orElse("(none)"));
                w.printf("length: %s m%n", info.dimensions().length());
                w.printf("width:  %s m%n", info.dimensions().width());
                w.printf("height: %s m%n", info.dimensions().height());
                w.printf("module: %s m (%s)%n", info.dimensions().module(),
                        info.explicitModule().isPresent() ? "from the PML" : "default rule, marker.md");
            }
            w.flush();
        }
    }
}

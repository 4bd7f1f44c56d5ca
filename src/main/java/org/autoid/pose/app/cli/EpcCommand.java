package org.autoid.pose.app.cli;

import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.SerializationFeature;
import org.autoid.pose.app.cli.options.ExitCodes;
import org.autoid.pose.app.cli.options.UsageErrors;
import org.autoid.pose.core.autoid.Epc;
import org.autoid.pose.core.autoid.EpcFormatException;
import org.autoid.pose.core.autoid.Gid96;
import org.autoid.pose.core.autoid.OnsName;
import org.autoid.pose.core.autoid.Sgtin96;
import org.autoid.pose.core.autoid.Sscc96;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;
import picocli.CommandLine;

import java.io.PrintWriter;
import java.util.LinkedHashMap;
import java.util.Map;
import java.util.concurrent.Callable;

/** {@code pose epc decode|encode}: the TDS 96-bit codecs on the command line. */
@Command(name = "epc", mixinStandardHelpOptions = true,
        description = "Decode and encode 96-bit EPCs (GID-96, SGTIN-96, SSCC-96).",
        subcommands = {EpcCommand.Decode.class, EpcCommand.Encode.class})
public final class EpcCommand implements Callable<Integer> {
    @Spec CommandLine.Model.CommandSpec spec;

    @Override
    public Integer call() {
        throw UsageErrors.of(spec, "give a subcommand: decode or encode (see pose epc --help)");
    }

    /** Parses an EPC argument; a bad one is a usage error with one clear line. */
    static Epc parseArgument(CommandLine.Model.CommandSpec spec, String text) {
        try {
            return Epc.parse(text);
        } catch (EpcFormatException e) {
            throw UsageErrors.of(spec, e.getMessage());
        }
    }

    @Command(name = "decode", mixinStandardHelpOptions = true,
            description = "Print scheme, fields, pure-identity URI, tag URI and hex of an EPC given as hex (H-prefixed BRI form too) or URI.")
    static final class Decode implements Callable<Integer> {
        @Spec CommandLine.Model.CommandSpec spec;
        @Parameters(paramLabel = "HEX|URI", description = "e.g. H355AB1C60003039000000001 or urn:epc:id:gid:95100000.12345.1")
        String epc;
        @Option(names = "--json", description = "JSON output") boolean json;

        @Override
        public Integer call() throws Exception {
            Epc e = parseArgument(spec, epc);
            Map<String, Object> out = new LinkedHashMap<>();
            out.put("scheme", e.scheme().tagName());
            out.put("fields", e.fields());
            out.put("pureUri", e.toPureUri());
            out.put("tagUri", e.toTagUri());
            out.put("hex", e.toHex());
            out.put("epcClass", e.epcClass().idpatUri());
            out.put("onsDomain", OnsName.of(e, OnsName.DEFAULT_ROOT));
            PrintWriter w = spec.commandLine().getOut();
            if (json) {
                w.println(new ObjectMapper().enable(SerializationFeature.INDENT_OUTPUT).writeValueAsString(out));
            } else {
                w.printf("scheme:     %s%n", out.get("scheme"));
                e.fields().forEach((k, v) -> w.printf("  %-16s %s%n", k + ":", v));
                w.printf("pure URI:   %s%n", e.toPureUri());
                w.printf("tag URI:    %s%n", e.toTagUri());
                w.printf("hex:        %s%n", e.toHex());
                w.printf("EPC class:  %s%n", out.get("epcClass"));
                w.printf("ONS domain: %s%n", out.get("onsDomain"));
            }
            w.flush();
            return ExitCodes.OK;
        }
    }

    @Command(name = "encode", mixinStandardHelpOptions = true,
            description = "Print the 96-bit hex of an EPC URI (pure-identity URIs encode with filter 0 unless --filter).")
    static final class Encode implements Callable<Integer> {
        @Spec CommandLine.Model.CommandSpec spec;
        @Parameters(paramLabel = "URI", description = "e.g. urn:epc:tag:sgtin-96:3.0614141.812345.6789") String uri;
        @Option(names = "--filter", paramLabel = "0..7", description = "filter value for SGTIN-96/SSCC-96") Integer filter;
        @Option(names = "--bri", description = "print in the BRI reader form, H + hex") boolean bri;

        @Override
        public Integer call() throws Exception {
            Epc e = parseArgument(spec, uri);
            if (filter != null) e = withFilter(e, filter);
            spec.commandLine().getOut().println((bri ? "H" : "") + e.toHex());
            spec.commandLine().getOut().flush();
            return ExitCodes.OK;
        }

        private Epc withFilter(Epc e, int filter) {
            try {
                if (e instanceof Sgtin96 s) return new Sgtin96(filter, s.companyPrefix(), s.itemReference(), s.serial());
                if (e instanceof Sscc96 s) return new Sscc96(filter, s.companyPrefix(), s.serialReference());
            } catch (IllegalArgumentException ex) {
                throw UsageErrors.of(spec, "--filter: " + ex.getMessage());
            }
            if (e instanceof Gid96) throw UsageErrors.of(spec, "--filter: GID-96 has no filter value");
            return e;
        }
    }
}

package org.autoid.pose.app.cli.options;

import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Model.OptionSpec;
import picocli.CommandLine.ParameterException;
import picocli.CommandLine;

import java.io.PrintWriter;

/**
 * The one way a bad command line is reported: every command throws {@link ParameterException}
 * (picocli does, while parsing; commands do for what they check after parsing), and
 * {@link #report} prints one line, {@code pose <command>: <what was wrong>}, and returns
 * {@link ExitCodes#USAGE}.
 */
public final class UsageErrors implements CommandLine.IParameterExceptionHandler {
    private UsageErrors() {}

    /** The handler to install on the root command line. */
    public static CommandLine.IParameterExceptionHandler handler() {
        return new UsageErrors();
    }

    /** A usage error of {@code spec}'s command (its message says what was wrong and where). */
    public static ParameterException of(CommandSpec spec, String message) {
        return new ParameterException(spec.commandLine(), message);
    }

    @Override
    public int handleParseException(ParameterException ex, String[] args) {
        CommandLine cmd = ex.getCommandLine();
        PrintWriter err = cmd.getErr();
        err.println(cmd.getCommandSpec().qualifiedName() + ": " + message(ex));
        err.flush();
        return ExitCodes.USAGE;
    }

    /** Our converters say what a value must be ("must be WxH ..."); put the option's name in front of it. */
    static String message(ParameterException ex) {
        if (ex.getCause() instanceof CommandLine.TypeConversionException t && ex.getArgSpec() instanceof OptionSpec o) {
            return o.longestName() + " " + t.getMessage();
        }
        String m = ex.getMessage();
        return m != null && m.startsWith("Error: ") ? m.substring("Error: ".length()) : m; // picocli's own group messages
    }
}

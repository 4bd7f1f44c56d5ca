package org.autoid.pose.app.cli;

import picocli.CommandLine;

import java.util.concurrent.Callable;

/** A bad command-line value found after parsing: one line on stderr, exit {@link PoseCommand#EXIT_USAGE}. */
final class BadArgument extends RuntimeException {
    BadArgument(String message) { super(message); }

    static int guard(CommandLine.Model.CommandSpec spec, Callable<Integer> body) throws Exception {
        try {
            return body.call();
        } catch (BadArgument e) {
            spec.commandLine().getErr().println("pose: " + e.getMessage());
            spec.commandLine().getErr().flush();
            return PoseCommand.EXIT_USAGE;
        }
    }
}

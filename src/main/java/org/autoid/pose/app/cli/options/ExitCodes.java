package org.autoid.pose.app.cli.options;

import picocli.CommandLine;

/** The exit codes of every {@code pose} command (their own class, so the batch package needs nothing of the root command). */
public final class ExitCodes {
    /** Done; everything that was asked for worked. */
    public static final int OK = CommandLine.ExitCode.OK;
    /** Ran, but something failed: a device, some images, a lookup, a write. */
    public static final int SOME_FAILED = CommandLine.ExitCode.SOFTWARE;
    /** Bad arguments: nothing was done. */
    public static final int USAGE = CommandLine.ExitCode.USAGE;

    private ExitCodes() {}
}

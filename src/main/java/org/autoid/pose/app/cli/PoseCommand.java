package org.autoid.pose.app.cli;

import org.autoid.pose.app.cli.options.ExitCodes;
import org.autoid.pose.app.cli.options.UsageErrors;
import picocli.CommandLine.Command;
import picocli.CommandLine;

import java.util.concurrent.Callable;

/**
 * The root {@code pose} command. Each mode of the program is a subcommand registered in
 * {@link #commandLine()}; {@code --batch} and {@code --station} are top-level flags that the
 * issues spell out, so they are rewritten to the matching subcommand before parsing.
 */
@Command(name = "pose", mixinStandardHelpOptions = true, version = "pose 0.1.0",
        description = {"Pose identification of boxes: RFID (BRI) + ONS/PML + one overhead camera.",
                "Without arguments: opens the operator's window (JavaFX GUI) on the simulated camera and reader.",
                "With a subcommand (or --batch): runs that mode without any window."})
public final class PoseCommand implements Callable<Integer> {

    /** Use {@link ExitCodes}; these names stay for code written against them before. */
    @Deprecated public static final int EXIT_OK = ExitCodes.OK, EXIT_SOME_FAILED = ExitCodes.SOME_FAILED, EXIT_USAGE = ExitCodes.USAGE;

    /** No subcommand and no option: the operator's window (the only path that loads JavaFX classes). */
    @Override
    public Integer call() {
        return org.autoid.pose.app.gui.GuiLauncher.launch(new String[0]);
    }

    public static CommandLine commandLine() {
        CommandLine cl = new CommandLine(new PoseCommand());
        // Subcommands: one line each. Keep this list sorted by issue.
        // (issue 2) bench
        cl.addSubcommand(new BenchCommand());
        cl.addSubcommand(new AccuracyCommand());
        cl.addSubcommand(new RenderCommand());
        cl.addSubcommand(new org.autoid.pose.app.cli.batch.BatchCommand());
        cl.addSubcommand(new EpcCommand());      // (issue 4) epc decode/encode
        cl.addSubcommand(new OnsCommand());      // (issue 4) ons resolve
        cl.addSubcommand(new PmlCommand());      // (issue 4) pml show
        cl.addSubcommand(new ReaderCommand());    // (issue 5) reader
        cl.addSubcommand(new ReaderSimCommand()); // (issue 5) reader-sim
        cl.addSubcommand(new StationCommand());   // (issue 6) station

        cl.addSubcommand(new MarkersCommand());   // (issue 8) markers
        cl.addSubcommand(new CalibrateCommand()); // (issue 8) calibrate
        cl.setParameterExceptionHandler(UsageErrors.handler()); // bad arguments: one line, exit 2
        cl.setExecutionExceptionHandler((ex, cmd, parsed) -> {
            cmd.getErr().println("pose: " + ex.getMessage());
            return ExitCodes.SOME_FAILED;
        });
        return cl;
    }

    public static int run(String[] args) {
        return commandLine().execute(rewriteModeFlags(args));
    }

    /** {@code --batch ...} → {@code batch ...}, {@code --station ...} → {@code station ...}. */
    static String[] rewriteModeFlags(String[] args) {
        if (args.length > 0 && (args[0].equals("--batch") || args[0].equals("--station"))) {
            String[] out = args.clone();
            out[0] = args[0].substring(2);
            return out;
        }
        return args;
    }
}

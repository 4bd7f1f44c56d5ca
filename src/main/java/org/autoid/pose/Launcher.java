package org.autoid.pose;

import org.autoid.pose.app.cli.PoseCommand;
import picocli.CommandLine;

/**
 * Entry point of {@code pose.jar}. Deliberately not a JavaFX {@code Application}: batch and
 * device commands must run on machines without a display and never start the FX toolkit.
 */
public final class Launcher {
    private Launcher() {}

    public static void main(String[] args) {
        System.exit(PoseCommand.run(args));
    }
}

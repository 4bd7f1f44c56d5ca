package org.autoid.pose.app.gui;

import javafx.application.Application;

/**
 * Plain entry to the window. Only the root command without arguments calls it, so no other mode
 * loads a JavaFX class or starts the toolkit.
 */
public final class GuiLauncher {
    private GuiLauncher() {}

    /** Opens the window and returns when it is closed. */
    public static int launch(String[] args) {
        try {
            Application.launch(PoseApp.class, args);
            return 0;
        } catch (RuntimeException | LinkageError e) {
            Throwable root = e;
            while (root.getCause() != null && root.getCause() != root) root = root.getCause();
            System.err.println("pose: cannot open the window: " + root.getMessage()
                    + " (a display is needed; every other mode runs without one: pose --help)");
            return 1;
        }
    }
}

package org.autoid.pose.app.gui;

import javafx.application.Application;
import javafx.stage.Stage;

/** The JavaFX application: the operator's window on the station (the simulated rig until a source is chosen). Started by {@link GuiLauncher}. */
public final class PoseApp extends Application {
    private MainWindow window;

    @Override
    public void start(Stage stage) {
        window = MainWindow.open(stage, GuiOptions.defaults());
    }

    @Override
    public void stop() {
        if (window != null) window.close();
    }
}

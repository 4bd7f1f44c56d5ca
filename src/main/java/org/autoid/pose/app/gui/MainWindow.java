package org.autoid.pose.app.gui;

import javafx.fxml.FXMLLoader;
import javafx.scene.Parent;
import javafx.scene.Scene;
import javafx.stage.Stage;

import java.io.IOException;
import java.io.UncheckedIOException;

/** Builds the main window in a stage (the application and the tests share this). */
public final class MainWindow {
    private final GuiContext context;
    private final MainController controller;
    private final Stage stage;

    private MainWindow(GuiContext context, MainController controller, Stage stage) {
        this.context = context; this.controller = controller; this.stage = stage;
    }

    /** Loads the views, shows the stage and starts the station on the simulated rig. FX thread. */
    public static MainWindow open(Stage stage, GuiOptions options) {
        GuiContext ctx = new GuiContext(options);
        FXMLLoader loader = new FXMLLoader(MainWindow.class.getResource("MainView.fxml"));
        Parent root;
        try {
            root = loader.load();
        } catch (IOException e) {
            throw new UncheckedIOException("cannot load the main view: " + e.getMessage(), e);
        }
        MainController mc = loader.getController();
        Scene scene = new Scene(root, 1180, 760);
        options.theme().apply(scene);
        stage.setTitle("Pose station — box pose from RFID + one camera");
        stage.setScene(scene);
        stage.sizeToScene(); // a reused stage keeps no size from an earlier scene
        mc.init(ctx, stage);
        stage.setOnHidden(e -> { ctx.close(); mc.close(); });
        stage.show();
        ctx.useSimulator();
        return new MainWindow(ctx, mc, stage);
    }

    public GuiContext context() { return context; }
    public MainController controller() { return controller; }
    public Stage stage() { return stage; }

    public void close() { context.close(); controller.close(); }
}

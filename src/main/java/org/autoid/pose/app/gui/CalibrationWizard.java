package org.autoid.pose.app.gui;

import javafx.fxml.FXMLLoader;
import javafx.geometry.Rectangle2D;
import javafx.scene.Parent;
import javafx.scene.Scene;
import javafx.stage.Screen;
import javafx.stage.Stage;

import java.io.IOException;
import java.io.UncheckedIOException;

/**
 * The calibration wizard's own stage, owned by the main window (not modal: the live view and the
 * camera source stay usable while views are captured). Built like {@link MainWindow}.
 */
public final class CalibrationWizard {
    static final double WIDTH = 1240, HEIGHT = 720; // inside Monocle's 1280 × 800 test screen

    private final Stage stage;
    private final CalibrationController controller;

    private CalibrationWizard(Stage stage, CalibrationController controller) { this.stage = stage; this.controller = controller; }

    /** Loads the view and shows it in a new stage over {@code owner}. FX thread. */
    static CalibrationWizard open(GuiContext ctx, Stage owner) {
        FXMLLoader loader = new FXMLLoader(CalibrationWizard.class.getResource("CalibrationWizard.fxml"));
        Parent root;
        try {
            root = loader.load();
        } catch (IOException e) {
            throw new UncheckedIOException("cannot load the calibration wizard: " + e.getMessage(), e);
        }
        CalibrationController c = loader.getController();
        Stage s = new Stage();
        s.initOwner(owner);
        s.setTitle("Calibrate camera");
        // Inside the owner's screen: centred on the owner, moved and shrunk to fit (a stage past
        // the edge of Monocle's headless screen also overflows its frame buffer).
        Rectangle2D b = screenOf(owner).getVisualBounds();
        double w = Math.min(WIDTH, b.getWidth()), h = Math.min(HEIGHT, b.getHeight());
        Scene scene = new Scene(root, w, h);
        Themes.of(owner.getScene()).apply(scene);
        s.setScene(scene);
        s.setX(clamp(owner.getX() + (owner.getWidth() - w) / 2, b.getMinX(), b.getMaxX() - w));
        s.setY(clamp(owner.getY() + (owner.getHeight() - h) / 2, b.getMinY(), b.getMaxY() - h));
        c.init(ctx, s);
        s.show();
        return new CalibrationWizard(s, c);
    }

    private static Screen screenOf(Stage owner) {
        var screens = Screen.getScreensForRectangle(owner.getX(), owner.getY(), Math.max(1, owner.getWidth()), Math.max(1, owner.getHeight()));
        return screens.isEmpty() ? Screen.getPrimary() : screens.get(0);
    }

    private static double clamp(double v, double lo, double hi) { return Math.max(lo, Math.min(v, hi)); }

    public Stage stage() { return stage; }
    public CalibrationController controller() { return controller; }
    public boolean showing() { return stage.isShowing(); }
    public void close() { stage.close(); }
}

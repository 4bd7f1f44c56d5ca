package org.autoid.pose.app.gui;

import javafx.fxml.FXML;
import javafx.scene.control.Label;
import javafx.scene.control.TextField;
import javafx.scene.layout.GridPane;
import javafx.stage.FileChooser;
import javafx.stage.Stage;
import org.autoid.pose.adapter.files.CameraFile;
import org.autoid.pose.core.geometry.CameraParams;

import java.io.File;
import java.io.IOException;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.Locale;
import java.util.Map;

/** Edits the camera parameters of geometry.md, validated by {@link CameraParams}; loads and saves the camera JSON. */
public final class CameraSettingsController {
    /** The fields, in the camera file's order. */
    public static final String[] KEYS = {"width", "height", "height_m", "fov_x_deg", "fov_y_deg", "tilt_x_deg", "tilt_y_deg", "lens_k", "cx", "cy"};

    @FXML private GridPane grid;
    @FXML private Label cameraMessage;
    private final Map<String, TextField> fields = new LinkedHashMap<>();
    private GuiContext ctx;
    private Stage stage;

    void init(GuiContext ctx, Stage stage) {
        this.ctx = ctx;
        this.stage = stage;
        int row = 0;
        for (String k : KEYS) {
            TextField f = new TextField();
            f.setId("cam_" + k);
            f.setPrefColumnCount(8);
            f.setOnAction(e -> onApply());
            fields.put(k, f);
            grid.addRow(row++, new Label(k), f);
        }
        show(ctx.cameraProperty().get());
        ctx.cameraProperty().addListener((o, a, p) -> show(p));
    }

    public TextField field(String key) { return fields.get(key); }
    public Label message() { return cameraMessage; }

    /** Fills the fields from {@code p}. */
    public void show(CameraParams p) {
        set("width", Integer.toString(p.width()));
        set("height", Integer.toString(p.height()));
        set("height_m", num(p.heightM()));
        set("fov_x_deg", num(p.fovXDeg()));
        set("fov_y_deg", num(p.fovYDeg()));
        set("tilt_x_deg", num(p.tiltXDeg()));
        set("tilt_y_deg", num(p.tiltYDeg()));
        set("lens_k", num(p.lensK()));
        set("cx", num(p.cx()));
        set("cy", num(p.cy()));
    }

    private void set(String k, String v) { TextField f = fields.get(k); if (!v.equals(f.getText())) f.setText(v); }

    private static String num(double v) { return String.format(Locale.ROOT, "%s", v); }

    /** The fields as camera parameters; the message names every bad field. */
    public CameraParams read() {
        StringBuilder bad = new StringBuilder();
        double[] v = new double[KEYS.length];
        for (int i = 0; i < KEYS.length; i++) {
            String t = fields.get(KEYS[i]).getText().trim();
            try {
                v[i] = i < 2 ? Integer.parseInt(t) : Double.parseDouble(t);
            } catch (NumberFormatException e) {
                if (bad.length() > 0) bad.append("; ");
                bad.append(KEYS[i]).append(i < 2 ? " must be a whole number" : " must be a number").append(" (was '").append(t).append("')");
            }
        }
        if (bad.length() > 0) throw new IllegalArgumentException(bad.toString());
        return new CameraParams((int) v[0], (int) v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8], v[9]);
    }

    /** Validates and applies the fields; shows CameraParams' message if they are bad. Returns whether applied. */
    public boolean apply() {
        try {
            ctx.applyCamera(read());
            cameraMessage.setText("applied");
            return true;
        } catch (IllegalArgumentException e) {
            cameraMessage.setText("camera: " + e.getMessage());
            return false;
        }
    }

    /** Loads a camera JSON (geometry.md) and applies it; errors are shown. Returns whether it loaded. */
    public boolean load(Path file) {
        try {
            CameraParams p = CameraFile.read(file);
            ctx.applyCamera(p);
            show(p);
            cameraMessage.setText("loaded " + file.getFileName());
            return true;
        } catch (IOException | RuntimeException e) {
            cameraMessage.setText("camera: " + e.getMessage());
            return false;
        }
    }

    /** Saves the fields (validated) as camera JSON. Returns whether it saved. */
    public boolean save(Path file) {
        try {
            CameraFile.write(read(), file);
            cameraMessage.setText("saved " + file.getFileName());
            return true;
        } catch (IOException | RuntimeException e) {
            cameraMessage.setText("camera: " + e.getMessage());
            return false;
        }
    }

    @FXML private void onApply() { apply(); }
    @FXML private void onLoad() { chooseAndLoad(); }
    @FXML private void onSave() { chooseAndSave(); }

    void chooseAndLoad() {
        File f = chooser().showOpenDialog(stage);
        if (f != null) load(f.toPath());
    }

    void chooseAndSave() {
        FileChooser fc = chooser();
        fc.setInitialFileName("camera.json");
        File f = fc.showSaveDialog(stage);
        if (f != null) save(f.toPath());
    }

    private static FileChooser chooser() {
        FileChooser fc = new FileChooser();
        fc.getExtensionFilters().add(new FileChooser.ExtensionFilter("camera JSON", "*.json"));
        return fc;
    }
}

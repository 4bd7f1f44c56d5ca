package org.autoid.pose.app.gui;

import javafx.fxml.FXML;
import javafx.scene.control.Button;
import javafx.scene.control.Label;
import javafx.scene.control.RadioButton;
import javafx.scene.control.TextField;
import javafx.stage.DirectoryChooser;
import javafx.stage.Stage;

import java.io.File;
import java.nio.file.Path;

/**
 * The camera-source part of the devices panel: the simulator or a folder of PNG frames. (Webcam,
 * MJPEG, reader and ONS choices come with the station integration.)
 */
public final class DevicesController {
    @FXML private RadioButton simRadio, folderRadio;
    @FXML private TextField folderField;
    @FXML private Button useButton;
    @FXML private Label sourceState, sourceError;
    private GuiContext ctx;
    private Stage stage;

    void init(GuiContext ctx, Stage stage) {
        this.ctx = ctx;
        this.stage = stage;
        sourceState.textProperty().bind(ctx.model().cameraStateProperty());
        sourceError.textProperty().bind(ctx.model().errorProperty());
        folderField.disableProperty().bind(simRadio.selectedProperty());
        simRadio.setOnAction(e -> ctx.useSimulator());
    }

    public TextField folderField() { return folderField; }
    public RadioButton folderRadio() { return folderRadio; }
    public RadioButton simRadio() { return simRadio; }
    public Button useButton() { return useButton; }
    public Label sourceError() { return sourceError; }

    @FXML private void onBrowse() {
        DirectoryChooser dc = new DirectoryChooser();
        dc.setTitle("Folder of PNG frames");
        File f = dc.showDialog(stage);
        if (f != null) { folderRadio.setSelected(true); folderField.setText(f.getPath()); onUse(); }
    }

    @FXML private void onUse() {
        if (simRadio.isSelected()) { ctx.useSimulator(); return; }
        String text = folderField.getText() == null ? "" : folderField.getText().trim();
        if (text.isEmpty()) { ctx.model().error("camera source: choose a folder of PNG frames first"); return; }
        try {
            ctx.useFolder(Path.of(text));
        } catch (java.nio.file.InvalidPathException e) {
            ctx.model().error("camera source: '" + text + "' is not a valid path");
        }
    }
}

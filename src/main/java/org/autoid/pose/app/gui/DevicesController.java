package org.autoid.pose.app.gui;

import javafx.application.Platform;
import javafx.fxml.FXML;
import javafx.scene.control.Button;
import javafx.scene.control.ComboBox;
import javafx.scene.control.Label;
import javafx.scene.control.RadioButton;
import javafx.scene.control.TextField;
import javafx.stage.DirectoryChooser;
import javafx.stage.Stage;
import org.autoid.pose.adapter.camera.WebcamFrameSource;
import org.autoid.pose.station.OnsChoice;
import org.autoid.pose.station.ReaderChoice;

import java.io.File;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

/**
 * The devices panel. Camera: the simulator (the live station on the simulated rig), the GUI's own
 * renderer without the station, a folder of PNG frames, an MJPEG URL or a webcam (the last two through the station). Reader for the
 * station sources: the simulator, a BRI reader over TCP (host[:port]) or a serial port (the ports
 * jSerialComm finds are listed); ONS: the embedded table or a DNS server. Every failure is shown in
 * the error label (and the status bar), never as a stack trace; slow device discovery runs off the
 * FX thread.
 */
public final class DevicesController {
    static final String READER_SIM = "simulator", READER_TCP = "TCP host[:port]", READER_SERIAL = "serial port";
    static final String ONS_EMBEDDED = "embedded table", ONS_DNS = "DNS server host:port";

    @FXML private RadioButton simRadio, rendererRadio, folderRadio, mjpegRadio, webcamRadio;
    @FXML private TextField folderField, mjpegField, webcamField, onsField;
    @FXML private ComboBox<String> readerChoice, readerField, onsChoice;
    @FXML private Button useButton, findWebcamsButton, browseButton;
    @FXML private javafx.scene.layout.HBox webcamBox;
    @FXML private Label sourceState, sourceError;
    private GuiContext ctx;
    private Stage stage;

    void init(GuiContext ctx, Stage stage) {
        this.ctx = ctx;
        this.stage = stage;
        sourceState.textProperty().bind(ctx.model().cameraStateProperty());
        sourceError.textProperty().bind(ctx.model().errorProperty());
        // one field row: the chosen source's field is shown (the folder's, disabled, for the simulators)
        folderField.visibleProperty().bind(mjpegRadio.selectedProperty().or(webcamRadio.selectedProperty()).not());
        folderField.disableProperty().bind(folderRadio.selectedProperty().not());
        browseButton.disableProperty().bind(folderRadio.selectedProperty().not());
        mjpegField.visibleProperty().bind(mjpegRadio.selectedProperty());
        webcamBox.visibleProperty().bind(webcamRadio.selectedProperty());
        simRadio.setOnAction(e -> ctx.useSimulator());
        readerChoice.getItems().setAll(READER_SIM, READER_TCP, READER_SERIAL);
        readerChoice.getSelectionModel().select(READER_SIM);
        readerField.disableProperty().bind(readerChoice.valueProperty().isEqualTo(READER_SIM));
        readerChoice.valueProperty().addListener((o, a, b) -> { if (READER_SERIAL.equals(b)) listSerialPorts(); else readerField.getItems().clear(); });
        onsChoice.getItems().setAll(ONS_EMBEDDED, ONS_DNS);
        onsChoice.getSelectionModel().select(ONS_EMBEDDED);
        onsField.disableProperty().bind(onsChoice.valueProperty().isEqualTo(ONS_EMBEDDED));
    }

    public TextField folderField() { return folderField; }
    public TextField mjpegField() { return mjpegField; }
    public RadioButton folderRadio() { return folderRadio; }
    public RadioButton simRadio() { return simRadio; }
    public RadioButton rendererRadio() { return rendererRadio; }
    public RadioButton mjpegRadio() { return mjpegRadio; }
    public RadioButton webcamRadio() { return webcamRadio; }
    public ComboBox<String> readerChoice() { return readerChoice; }
    public ComboBox<String> onsChoice() { return onsChoice; }
    public Button useButton() { return useButton; }
    public Label sourceError() { return sourceError; }

    /** Lists the serial ports jSerialComm finds (off the FX thread: it may load native code). */
    private void listSerialPorts() {
        Thread t = new Thread(() -> {
            List<String> names = new ArrayList<>();
            String err = null;
            try {
                for (com.fazecast.jSerialComm.SerialPort p : com.fazecast.jSerialComm.SerialPort.getCommPorts()) names.add(p.getSystemPortPath());
            } catch (Throwable e) {
                err = "reader: cannot list serial ports: " + e.getMessage();
            }
            String e2 = names.isEmpty() && err == null ? "reader: no serial ports found (type a port name)" : err;
            Platform.runLater(() -> {
                readerField.getItems().setAll(names);
                if (!names.isEmpty() && (readerField.getValue() == null || readerField.getValue().isBlank())) readerField.setValue(names.get(0));
                if (e2 != null) ctx.model().error(e2);
            });
        }, "gui-serial-ports");
        t.setDaemon(true);
        t.start();
    }

    @FXML private void onFindWebcams() {
        ctx.model().cameraState("camera: looking for webcams…");
        Thread t = new Thread(() -> {
            try {
                List<String> cams = WebcamFrameSource.listDevices();
                ctx.model().cameraState(cams.isEmpty() ? "camera: no webcam found" : "camera: webcams: " + String.join("; ", cams));
                if (cams.isEmpty()) ctx.model().error("camera source: no webcam found");
            } catch (Throwable e) {
                ctx.model().error("camera source: webcams: " + e.getMessage());
                ctx.model().cameraState("camera: no webcam");
            }
        }, "gui-webcam-list");
        t.setDaemon(true);
        t.start();
    }

    @FXML private void onBrowse() {
        DirectoryChooser dc = new DirectoryChooser();
        dc.setTitle("Folder of PNG frames");
        File f = dc.showDialog(stage);
        if (f != null) { folderRadio.setSelected(true); folderField.setText(f.getPath()); onUse(); }
    }

    private static String text(TextField f) { return f.getText() == null ? "" : f.getText().trim(); }

    @FXML private void onUse() {
        String rc = readerChoice.getValue();
        String arg = readerField.getEditor().getText();
        ctx.setReader(READER_TCP.equals(rc) ? ReaderChoice.tcp(arg) : READER_SERIAL.equals(rc) ? ReaderChoice.serial(arg) : ReaderChoice.simulator());
        ctx.setOns(ONS_DNS.equals(onsChoice.getValue()) && !text(onsField).isEmpty() ? OnsChoice.dns(text(onsField)) : OnsChoice.embedded());
        if (ONS_DNS.equals(onsChoice.getValue()) && text(onsField).isEmpty()) { ctx.model().error("ONS: give the DNS server as host:port"); return; }
        if (simRadio.isSelected()) { ctx.model().error(null); ctx.useSimulator(); return; }
        if (rendererRadio.isSelected()) { ctx.model().error(null); ctx.useRendererOnly(); return; }
        if (mjpegRadio.isSelected()) {
            String url = text(mjpegField);
            if (url.isEmpty()) { ctx.model().error("camera source: type an MJPEG URL first"); return; }
            ctx.useMjpeg(url);
            return;
        }
        if (webcamRadio.isSelected()) {
            try {
                int i = Integer.parseInt(text(webcamField));
                if (i < 0) throw new NumberFormatException();
                ctx.useWebcam(i);
            } catch (NumberFormatException e) {
                ctx.model().error("camera source: webcam index must be a whole number ≥ 0 (was '" + text(webcamField) + "')");
            }
            return;
        }
        String t = text(folderField);
        if (t.isEmpty()) { ctx.model().error("camera source: choose a folder of PNG frames first"); return; }
        try {
            ctx.useFolder(Path.of(t));
        } catch (java.nio.file.InvalidPathException e) {
            ctx.model().error("camera source: '" + t + "' is not a valid path");
        }
    }
}

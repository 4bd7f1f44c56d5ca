package org.autoid.pose.app.gui;

import javafx.fxml.FXML;
import javafx.scene.control.MenuItem;
import javafx.scene.control.RadioMenuItem;
import javafx.scene.control.Tab;
import javafx.scene.control.TabPane;
import javafx.scene.image.WritableImage;
import javafx.scene.layout.BorderPane;
import javafx.stage.FileChooser;
import javafx.stage.Stage;
import org.autoid.pose.adapter.files.PoseRecord;
import org.autoid.pose.adapter.files.PoseRecordWriter;
import org.autoid.pose.adapter.image.ImageFiles;
import org.autoid.pose.app.gui.feed.FrameProcessor;
import org.autoid.pose.app.gui.model.FrameResult;
import org.autoid.pose.app.gui.view.FxImages;

import java.io.File;
import java.io.IOException;
import java.io.Writer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;

/** The main view: menus, the tab pane, and the sub-views' controllers (injected by fx:include). */
public final class MainController {
    @FXML private BorderPane root;
    @FXML private TabPane tabs;
    @FXML private Tab liveTab, pipelineTab, autoIdTab, siteTab;
    @FXML private RadioMenuItem lightTheme, darkTheme;
    @FXML private MenuItem calibrateItem;
    @FXML private LiveViewController liveController;
    @FXML private PipelineController pipelineController;
    @FXML private TablePlanController tableController;
    @FXML private ObjectViewController objectController;
    @FXML private DevicesController devicesController;
    @FXML private CameraSettingsController cameraController;
    @FXML private StatusBarController statusController;
    @FXML private AutoIdController autoIdController;
    @FXML private FaultsController faultsController;
    @FXML private SiteController siteController; // (issue 14) the Site tab
    @FXML private TracksController tracksController; // (issue 13) the Tracks panel

    private GuiContext ctx;
    private Stage stage;
    private CalibrationWizard wizard;

    void init(GuiContext ctx, Stage stage) {
        this.ctx = ctx;
        this.stage = stage;
        liveController.init(ctx);
        pipelineController.init(ctx, pipelineTab.selectedProperty());
        tableController.init(ctx);
        objectController.init(ctx);
        devicesController.init(ctx, stage);
        cameraController.init(ctx, stage);
        statusController.init(ctx);
        autoIdController.init(ctx);
        faultsController.init(ctx);
        siteController.init(ctx);
        tracksController.init(ctx);
        boolean dark = Themes.of(stage.getScene()) == Themes.DARK;
        (dark ? darkTheme : lightTheme).setSelected(true);
        tableController.setDark(dark);
    }

    /** Stops the controllers' workers and closes the wizard (the window is closing). */
    void close() {
        pipelineController.close();
        autoIdController.close();
        siteController.close();
        if (wizard != null) wizard.close();
    }

    /** Opens the calibration wizard in its own stage, or brings the open one to the front. FX thread. */
    public CalibrationWizard openCalibration() {
        if (wizard != null && wizard.showing()) {
            wizard.stage().toFront();
        } else {
            wizard = CalibrationWizard.open(ctx, stage);
        }
        return wizard;
    }

    /** The wizard last opened (null if never). */
    public CalibrationWizard calibration() { return wizard; }
    public MenuItem calibrateItem() { return calibrateItem; }

    public LiveViewController live() { return liveController; }
    public PipelineController pipeline() { return pipelineController; }
    public TablePlanController table() { return tableController; }
    public DevicesController devices() { return devicesController; }
    public CameraSettingsController camera() { return cameraController; }
    public StatusBarController status() { return statusController; }
    public TabPane tabs() { return tabs; }
    public Tab liveTab() { return liveTab; }
    public Tab pipelineTab() { return pipelineTab; }
    public Tab autoIdTab() { return autoIdTab; }
    public AutoIdController autoId() { return autoIdController; }
    public FaultsController faults() { return faultsController; }
    public Tab siteTab() { return siteTab; }
    public SiteController site() { return siteController; }
    public TracksController tracks() { return tracksController; }

    public void setTheme(Themes t) {
        t.apply(stage.getScene());
        if (wizard != null && wizard.showing()) t.apply(wizard.stage().getScene());
        (t == Themes.DARK ? darkTheme : lightTheme).setSelected(true);
        tableController.setDark(t == Themes.DARK);
    }

    @FXML private void onLightTheme() { setTheme(Themes.LIGHT); }
    @FXML private void onDarkTheme() { setTheme(Themes.DARK); }
    @FXML private void onQuit() { stage.close(); }
    @FXML private void onCalibrate() { openCalibration(); }
    @FXML private void onLoadCamera() { cameraController.chooseAndLoad(); }
    @FXML private void onSaveCamera() { cameraController.chooseAndSave(); }
    @FXML private void onSaveFrame() { choose("frame.png", "PNG image", "*.png").ifPresent(this::reportingSaveFrame); }
    @FXML private void onSaveOverlay() { choose("overlay.png", "PNG image", "*.png").ifPresent(this::reportingSaveOverlay); }
    @FXML private void onSavePose() { choose("pose.json", "JSON", "*.json").ifPresent(this::reportingSavePose); }

    private java.util.Optional<Path> choose(String name, String what, String pattern) {
        FileChooser fc = new FileChooser();
        fc.setInitialFileName(name);
        fc.getExtensionFilters().add(new FileChooser.ExtensionFilter(what, pattern));
        File f = fc.showSaveDialog(stage);
        return java.util.Optional.ofNullable(f).map(File::toPath);
    }

    private void reportingSaveFrame(Path p) { report(() -> saveFrame(p), "frame saved to " + p); }
    private void reportingSaveOverlay(Path p) { report(() -> saveOverlay(p), "overlay image saved to " + p); }
    private void reportingSavePose(Path p) { report(() -> savePose(p), "pose record saved to " + p); }

    private interface IoAction { void run() throws IOException; }

    private void report(IoAction a, String done) {
        try {
            a.run();
            ctx.model().error(null);
            statusController.note(done);
        } catch (IOException | RuntimeException e) {
            ctx.model().error("export: " + e.getMessage());
        }
    }

    private FrameResult current() throws IOException {
        FrameResult fr = ctx.model().getFrameResult();
        if (fr == null) throw new IOException("no frame yet");
        return fr;
    }

    /** Writes the current camera frame (as received, without overlay). FX thread. */
    public void saveFrame(Path file) throws IOException {
        ImageFiles.write(current().frame(), file);
    }

    /** Writes a snapshot of the live view: the fitted image with its overlay, at the view's size. FX thread. */
    public void saveOverlay(Path file) throws IOException {
        current();
        WritableImage snap = liveController.surface().snapshot(null, null);
        ImageFiles.write(FxImages.toRgb(snap), file);
    }

    /** Writes the current pose as one JSON object with the batch's keys. FX thread. */
    public void savePose(Path file) throws IOException {
        FrameResult fr = current();
        String epc = liveController.currentEpc();
        PoseRecord rec = PoseRecord.of(fr.source(), epc, fr.pose(), FrameProcessor.MODULE_TOLERANCE);
        try (Writer w = Files.newBufferedWriter(file, StandardCharsets.UTF_8);
             PoseRecordWriter rw = new PoseRecordWriter(w, PoseRecordWriter.Format.JSONL)) {
            rw.write(rec);
        }
    }
}

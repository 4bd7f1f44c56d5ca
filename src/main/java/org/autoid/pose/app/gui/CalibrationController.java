package org.autoid.pose.app.gui;

import javafx.beans.binding.Bindings;
import javafx.beans.binding.BooleanExpression;
import javafx.fxml.FXML;
import javafx.geometry.Pos;
import javafx.scene.canvas.GraphicsContext;
import javafx.scene.control.Button;
import javafx.scene.control.CheckBox;
import javafx.scene.control.ChoiceBox;
import javafx.scene.control.Label;
import javafx.scene.control.ListCell;
import javafx.scene.control.ListView;
import javafx.scene.control.RadioButton;
import javafx.scene.control.TextArea;
import javafx.scene.control.TextField;
import javafx.scene.image.ImageView;
import javafx.scene.layout.HBox;
import javafx.scene.layout.VBox;
import javafx.stage.FileChooser;
import javafx.stage.Stage;
import javafx.stage.Window;
import org.autoid.pose.adapter.files.CameraFile;
import org.autoid.pose.app.gui.calib.CalibrationSession;
import org.autoid.pose.app.gui.calib.CalibrationWorker;
import org.autoid.pose.app.gui.calib.CapturedView;
import org.autoid.pose.app.gui.model.FrameResult;
import org.autoid.pose.app.gui.view.ImageCanvasPane;
import org.autoid.pose.app.gui.view.ImageFit;
import org.autoid.pose.app.gui.view.MarkerOverlay;
import org.autoid.pose.app.gui.view.ResidualOverlay;
import org.autoid.pose.core.calib.CalibrationReport;
import org.autoid.pose.core.calib.CalibrationSheet;
import org.autoid.pose.core.calib.CameraCalibrator;
import org.autoid.pose.core.calib.SheetMatcher;
import org.autoid.pose.core.calib.SheetView;
import org.autoid.pose.core.calib.SimulatedSheet;
import org.autoid.pose.core.geometry.CameraParams;
import org.autoid.pose.core.print.PageSize;
import org.autoid.pose.core.vision.DetectorConfig;
import org.autoid.pose.core.vision.MarkerDetector;
import org.autoid.pose.core.vision.MarkerObservation;
import org.autoid.pose.core.vision.Polarity;
import org.autoid.pose.core.vision.image.RgbU8;

import java.io.File;
import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Collections;
import java.util.IdentityHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Set;
import java.util.function.DoublePredicate;
import java.util.function.Function;

/**
 * The calibration wizard (docs/calibration.md, "Calibrating in the window"): captures views of the
 * calibration sheet from the live frame or renders the simulated sheet, shows what was detected
 * and identified, fits the camera as {@code pose calibrate} does, draws the residuals, saves
 * camera.json and applies it to the window. Rendering, detection and the fit run on the
 * {@link CalibrationWorker}'s thread; this controller only reads controls and shows results.
 */
public final class CalibrationController {
    static final String LIVE_HINT = "Live frame: lay the printed sheet flat in view and capture 5 to 8 views, moving it between them "
            + "(centre, each corner, different angles). With a camera tilted less than about 10°, put two views on a block and give its height.";
    static final String SIM_HINT = "Simulated sheet: each capture renders the sheet through the simulator's camera at the next of six planned places "
            + "(centre, corners, top; views 3 and 5 on a 50 mm block), so a fit can recover the simulated camera without hardware.";

    @FXML private ChoiceBox<String> sheetChoice, polarityChoice;
    @FXML private RadioButton liveRadio, simulatedRadio;
    @FXML private TextField raisedField, fixKField, fixHeightField, fixFovField, maxRmsField;
    @FXML private CheckBox fixKCheck, fixHeightCheck, fixFovCheck, principalCheck, useAfterSaveCheck;
    @FXML private Button captureButton, removeButton, removeAllButton, calibrateButton, saveButton, useButton;
    @FXML private ListView<CapturedView> viewList;
    @FXML private ImageCanvasPane preview;
    @FXML private Label sourceHint, previewCaption, resultLabel, messageLabel;
    @FXML private TextArea reportArea;

    private final CalibrationSession session = new CalibrationSession();
    private final CalibrationWorker worker = new CalibrationWorker();
    private GuiContext ctx;
    private Stage stage;
    private Function<Window, Path> saveChooser = CalibrationController::chooseSavePath;
    private int residualsDrawn;

    void init(GuiContext ctx, Stage stage) {
        this.ctx = ctx;
        this.stage = stage;
        sheetChoice.getItems().setAll("letter", "a4");
        sheetChoice.setValue("letter");
        polarityChoice.getItems().setAll("auto", "light", "dark");
        polarityChoice.setValue("auto");
        // The simulators show the box, not the sheet: their natural calibration source is the rendered sheet.
        (ctx.simulatedProperty().get() ? simulatedRadio : liveRadio).setSelected(true);
        raisedField.disableProperty().bind(simulatedRadio.selectedProperty());
        sourceHint.textProperty().bind(Bindings.when(simulatedRadio.selectedProperty()).then(SIM_HINT).otherwise(LIVE_HINT));
        CameraParams cam = ctx.cameraProperty().get();
        fixKField.setText(Double.toString(cam.lensK()));
        fixHeightField.setText(Double.toString(cam.heightM()));
        fixFovField.setText(Double.toString(cam.fovXDeg()));
        fixKField.disableProperty().bind(fixKCheck.selectedProperty().not());
        fixHeightField.disableProperty().bind(fixHeightCheck.selectedProperty().not());
        fixFovField.disableProperty().bind(fixFovCheck.selectedProperty().not());
        BooleanExpression busy = session.busyProperty(), none = Bindings.isEmpty(session.views());
        captureButton.disableProperty().bind(busy);
        removeButton.disableProperty().bind(busy.or(viewList.getSelectionModel().selectedItemProperty().isNull()));
        removeAllButton.disableProperty().bind(busy.or(none));
        calibrateButton.disableProperty().bind(busy.or(none));
        saveButton.disableProperty().bind(busy.or(session.resultProperty().isNull()));
        useButton.disableProperty().bind(busy.or(session.resultProperty().isNull()));
        viewList.setItems(session.views());
        viewList.setCellFactory(l -> new ViewCell());
        viewList.getSelectionModel().selectedItemProperty().addListener((o, a, v) -> showPreview(v));
        session.resultProperty().addListener((o, a, r) -> showFit());
        session.refusalProperty().addListener((o, a, r) -> showFit());
        preview.setPainter(this::paint);
        previewCaption.setText("Outlines: sheet markers identified (faded: detected, not identified). After a fit: residuals × "
                + (int) ResidualOverlay.EXAGGERATION + ", from each detected corner toward the fitted camera's corner; a red ring marks the worst corner.");
        stage.setOnHidden(e -> worker.close());
    }

    // ---- for the window's tests ----
    public CalibrationSession session() { return session; }
    public Button captureButton() { return captureButton; }
    public Button calibrateButton() { return calibrateButton; }
    public Button saveButton() { return saveButton; }
    public Button useButton() { return useButton; }
    public Button removeButton() { return removeButton; }
    public Button removeAllButton() { return removeAllButton; }
    public RadioButton liveRadio() { return liveRadio; }
    public RadioButton simulatedRadio() { return simulatedRadio; }
    public ChoiceBox<String> sheetChoice() { return sheetChoice; }
    public TextField maxRmsField() { return maxRmsField; }
    public TextField raisedField() { return raisedField; }
    public CheckBox fixKCheck() { return fixKCheck; }
    public CheckBox useAfterSaveCheck() { return useAfterSaveCheck; }
    public ListView<CapturedView> viewList() { return viewList; }
    public ImageCanvasPane preview() { return preview; }
    public Label resultLabel() { return resultLabel; }
    public Label messageLabel() { return messageLabel; }
    public TextArea reportArea() { return reportArea; }
    /** Residual vectors drawn in the last repaint of the preview. */
    public int residualsDrawn() { return residualsDrawn; }
    /** Where "Save camera.json…" writes; the default asks with a file chooser (tests give a path). */
    public void setSaveChooser(Function<Window, Path> chooser) { saveChooser = chooser; }

    // ---- capture ----

    @FXML private void onCapture() {
        message(null, false);
        CalibrationSheet sheet = CalibrationSheet.of(PageSize.parse(sheetChoice.getValue()));
        Polarity pol = Polarity.parse(polarityChoice.getValue());
        if (simulatedRadio.isSelected()) captureSimulated(sheet, pol);
        else captureLive(sheet, pol);
    }

    private void captureSimulated(CalibrationSheet sheet, Polarity pol) {
        CameraParams cam = ctx.simulatedCamera();
        String size = session.sizeProblem(cam.width(), cam.height());
        if (size != null) { message(size, true); return; }
        int i = session.nextSimulated();
        SimulatedSheet.Placement p = SimulatedSheet.placement(cam, i);
        boolean lightPrint = pol == Polarity.LIGHT; // "auto" and "dark": the sheet's default black on white
        capture(() -> {
            RgbU8 img = SimulatedSheet.render(sheet, cam, p, lightPrint, 100 + i).image();
            return new CapturedView(img, SheetView.detect(detector(pol), sheet, img, p.z()), "simulated: " + p.describe());
        });
    }

    private void captureLive(CalibrationSheet sheet, Polarity pol) {
        FrameResult fr = ctx.model().getFrameResult();
        if (fr == null) {
            message("no live frame yet: choose a camera source in the main window (Camera source), or capture the simulated sheet", true);
            return;
        }
        double zMm;
        try {
            zMm = Double.parseDouble(raisedField.getText().trim());
            if (!(zMm >= 0 && zMm < 1000)) throw new NumberFormatException();
        } catch (NumberFormatException e) {
            message("sheet raised by: give the block's height in millimetres, 0 for the table (was '" + raisedField.getText() + "')", true);
            return;
        }
        RgbU8 frame = fr.frame(); // feeds never change a frame after handing it over
        String size = session.sizeProblem(frame.width, frame.height);
        if (size != null) { message(size, true); return; }
        String origin = "live: " + fr.source() + (zMm > 0 ? String.format(Locale.ROOT, ", sheet on a %.0f mm block", zMm) : ", sheet on the table");
        capture(() -> new CapturedView(frame, SheetView.detect(detector(pol), sheet, frame, zMm / 1000), origin));
    }

    /** A detector per job: jobs run on the worker thread and detectors are not thread-safe. */
    private static MarkerDetector detector(Polarity pol) { return new MarkerDetector(DetectorConfig.defaults().withPolarity(pol)); }

    private void capture(java.util.concurrent.Callable<CapturedView> job) {
        session.busyProperty().set(true);
        worker.run(job, v -> {
            session.busyProperty().set(false);
            session.views().add(v);
            viewList.getSelectionModel().select(v);
            if (!v.sheet().enough())
                message(String.format(Locale.ROOT, "view %d: %s — the fit needs at least %d identified markers per view: is the sheet in view, flat and sharp? Remove the view or capture again.",
                        session.views().size(), v.sheet().summary(), CameraCalibrator.MIN_MARKERS_PER_VIEW), true);
        }, why -> { session.busyProperty().set(false); message("capture " + why, true); });
    }

    @FXML private void onRemove() {
        CapturedView v = viewList.getSelectionModel().getSelectedItem();
        if (v != null) session.views().remove(v);
        message(null, false);
    }

    @FXML private void onRemoveAll() { session.views().clear(); message(null, false); }

    // ---- fit ----

    @FXML private void onCalibrate() { calibrate(); }

    /** Starts the fit of the views listed; returns false (with the reason shown) if the options are bad. */
    public boolean calibrate() {
        message(null, false);
        CameraCalibrator.Options o;
        try {
            o = options();
        } catch (IllegalArgumentException e) {
            message(e.getMessage(), true);
            return false;
        }
        if (session.views().isEmpty()) { message("capture some views first", true); return false; }
        List<CameraCalibrator.View> views = session.calibratorViews();
        int w = session.views().get(0).sheet().width(), h = session.views().get(0).sheet().height();
        session.busyProperty().set(true);
        resultLabel.setText("fitting " + views.size() + " views…");
        worker.run(() -> CameraCalibrator.calibrate(w, h, views, o),
                r -> { session.busyProperty().set(false); session.succeeded(r); },
                why -> { session.busyProperty().set(false); session.refused(why); });
        return true;
    }

    /** The fit's options from the controls, as {@code pose calibrate}'s; the message names every bad field. */
    CameraCalibrator.Options options() {
        List<String> bad = new ArrayList<>();
        Double k = fixKCheck.isSelected() ? number(fixKField, "fix lens k", v -> Math.abs(v) < 1, "a number in (-1, 1)", bad) : null;
        Double hm = fixHeightCheck.isSelected() ? number(fixHeightField, "fix height", v -> v > 0 && v < 100, "a height in metres > 0", bad) : null;
        Double fov = fixFovCheck.isSelected() ? number(fixFovField, "fix fov", v -> v > 0 && v < 180, "degrees in (0, 180)", bad) : null;
        Double rms = number(maxRmsField, "max RMS", v -> v > 0, "a number of pixels > 0", bad);
        if (!bad.isEmpty()) throw new IllegalArgumentException(String.join("; ", bad));
        return CameraCalibrator.Options.defaults().withFixedK(k).withFixedHeight(hm).withFixedFov(fov)
                .withPrincipalPoint(principalCheck.isSelected()).withMaxRms(rms);
    }

    private static Double number(TextField f, String label, DoublePredicate ok, String what, List<String> bad) {
        String t = f.getText() == null ? "" : f.getText().trim();
        try {
            double v = Double.parseDouble(t);
            if (ok.test(v)) return v;
        } catch (NumberFormatException e) {
            // reported below
        }
        bad.add(label + " must be " + what + " (was '" + t + "')");
        return null;
    }

    private void showFit() {
        CameraCalibrator.Result r = session.result();
        String refusal = session.refusal();
        resultLabel.getStyleClass().remove("error-label");
        if (r != null) {
            resultLabel.setText(String.format(Locale.ROOT, "Accepted: reprojection RMS %.3f px, worst corner %.3f px. Save it, or use it in this window.",
                    r.rmsPx(), r.maxErrorPx()));
            reportArea.setText(String.join("\n", CalibrationReport.lines(r)));
        } else if (refusal != null) {
            resultLabel.getStyleClass().add("error-label");
            resultLabel.setText("Refused: " + refusal);
            reportArea.setText("refused: " + refusal);
        } else {
            resultLabel.setText(session.views().isEmpty() ? "" : "not fitted yet");
            reportArea.clear();
        }
        viewList.refresh();
        preview.repaint();
    }

    // ---- save / use ----

    @FXML private void onSave() {
        Path p = saveChooser.apply(stage);
        if (p != null) save(p);
    }

    @FXML private void onUse() { use(); }

    /** Writes the fitted camera as camera.json (atomically); then applies it if "and use it in this window" is ticked. */
    public boolean save(Path file) {
        CameraCalibrator.Result r = session.result();
        if (r == null) { message("nothing to save: calibrate first", true); return false; }
        try {
            CameraFile.write(r.camera(), file);
        } catch (IOException | RuntimeException e) {
            message("camera.json not saved: " + e.getMessage(), true);
            return false;
        }
        if (useAfterSaveCheck.isSelected() && !apply(r.camera())) return true;
        message("saved " + file + (useAfterSaveCheck.isSelected() ? "; the window now uses this camera" : ""), false);
        return true;
    }

    /** Applies the fitted camera to the window, as the camera settings panel applies its fields. */
    public boolean use() {
        CameraCalibrator.Result r = session.result();
        if (r == null) { message("nothing to use: calibrate first", true); return false; }
        if (!apply(r.camera())) return false;
        message("the window now uses the calibrated camera (see Camera settings)", false);
        return true;
    }

    private boolean apply(CameraParams p) {
        try {
            ctx.applyCamera(p);
            return true;
        } catch (RuntimeException e) {
            message("use in this window: " + e.getMessage(), true);
            return false;
        }
    }

    private static Path chooseSavePath(Window owner) {
        FileChooser fc = new FileChooser();
        fc.setInitialFileName("camera.json");
        fc.getExtensionFilters().add(new FileChooser.ExtensionFilter("camera JSON", "*.json"));
        File f = fc.showSaveDialog(owner);
        return f == null ? null : f.toPath();
    }

    private void message(String text, boolean error) {
        messageLabel.setText(text);
        messageLabel.getStyleClass().removeAll("error-label", "message-label");
        messageLabel.getStyleClass().add(error ? "error-label" : "message-label");
    }

    // ---- preview ----

    private void showPreview(CapturedView v) {
        preview.setImage(v == null ? null : v.fxImage());
    }

    private void paint(GraphicsContext g, ImageFit fit) {
        residualsDrawn = 0;
        CapturedView v = viewList.getSelectionModel().getSelectedItem();
        if (v == null) return;
        Set<MarkerObservation> identified = Collections.newSetFromMap(new IdentityHashMap<>());
        for (SheetMatcher.Match m : v.sheet().matches()) identified.add(m.seen());
        for (MarkerObservation m : v.sheet().detected()) MarkerOverlay.drawMarker(g, fit, m, identified.contains(m));
        int i = session.views().indexOf(v);
        CameraCalibrator.Result r = session.result();
        String rms = "";
        if (r != null && i >= 0 && i < r.residuals().size()) {
            residualsDrawn = ResidualOverlay.draw(g, fit, r.residuals().get(i), r.maxErrorPx());
            rms = String.format(Locale.ROOT, ", RMS %.3f px", r.viewRmsPx().get(i));
        }
        MarkerOverlay.drawLabel(g, fit, "view " + (i + 1) + ": " + v.sheet().summary() + rms, v.sheet().enough());
    }

    /** A list row: thumbnail, name and origin, what was found, and the flag or the view's RMS after a fit. */
    private final class ViewCell extends ListCell<CapturedView> {
        private final ImageView thumb = new ImageView();
        private final Label title = new Label(), found = new Label(), status = new Label();
        private final HBox row = new HBox(6, thumb, new VBox(1, title, found, status));

        ViewCell() {
            thumb.setFitWidth(72);
            thumb.setFitHeight(54);
            thumb.setPreserveRatio(true);
            row.setAlignment(Pos.CENTER_LEFT);
            title.getStyleClass().add("strong");
            title.setWrapText(true);
            found.setWrapText(true);
            status.setWrapText(true);
            title.setMaxWidth(190);
            found.setMaxWidth(190);
            status.setMaxWidth(190);
        }

        @Override
        protected void updateItem(CapturedView v, boolean empty) {
            super.updateItem(v, empty);
            if (empty || v == null) { setGraphic(null); setText(null); return; }
            int i = getIndex();
            thumb.setImage(v.fxImage());
            title.setText("view " + (i + 1) + " — " + v.origin());
            found.setText(v.sheet().summary());
            status.getStyleClass().removeAll("calib-flagged", "calib-ok");
            CameraCalibrator.Result r = session.result();
            if (!v.sheet().enough()) {
                status.setText("⚠ too few identified: the fit needs " + CameraCalibrator.MIN_MARKERS_PER_VIEW + " per view");
                status.getStyleClass().add("calib-flagged");
            } else if (r != null && i < r.viewRmsPx().size()) {
                status.setText(String.format(Locale.ROOT, "RMS %.3f px", r.viewRmsPx().get(i)));
                status.getStyleClass().add("calib-ok");
            } else {
                status.setText(v.sheet().sheetZ() > 0 ? String.format(Locale.ROOT, "sheet at z = %.0f mm", v.sheet().sheetZ() * 1000) : "");
                status.getStyleClass().add("calib-ok");
            }
            setText(null);
            setGraphic(row);
        }
    }
}

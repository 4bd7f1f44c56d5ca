package org.autoid.pose.app.gui;

import javafx.beans.binding.Bindings;
import javafx.fxml.FXML;
import javafx.scene.control.Label;
import org.autoid.pose.app.gui.model.FrameResult;

import java.util.List;
import java.util.stream.Collectors;

/** Status bar: frames/s, per-stage latency, camera and reader state, the last error. */
public final class StatusBarController {
    @FXML private Label fpsLabel, stagesLabel, cameraLabel, readerLabel, errorLabel;
    private final javafx.beans.property.StringProperty note = new javafx.beans.property.SimpleStringProperty();

    void init(GuiContext ctx) {
        var m = ctx.model();
        fpsLabel.textProperty().bind(Bindings.createStringBinding(() -> String.format("%.1f frames/s", m.framesPerSecondProperty().get()),
                m.framesPerSecondProperty()));
        stagesLabel.textProperty().bind(Bindings.createStringBinding(() -> stages(m.stageTimesProperty().get()), m.stageTimesProperty()));
        cameraLabel.textProperty().bind(m.cameraStateProperty());
        readerLabel.textProperty().bind(m.readerStateProperty());
        errorLabel.textProperty().bind(Bindings.createStringBinding(() -> m.getError() != null ? m.getError() : note.get() != null ? note.get() : "",
                m.errorProperty(), note));
    }

    static String stages(List<FrameResult.StageTime> t) {
        if (t == null || t.isEmpty()) return "";
        return t.stream().map(s -> String.format("%s %.1f", s.name(), s.millis())).collect(Collectors.joining(" · ")) + " ms";
    }

    /** A passing note (e.g. "saved …"), shown while there is no error. */
    void note(String text) { note.set(text); }

    public Label errorLabel() { return errorLabel; }
    public Label fpsLabel() { return fpsLabel; }
    public Label stagesLabel() { return stagesLabel; }
}

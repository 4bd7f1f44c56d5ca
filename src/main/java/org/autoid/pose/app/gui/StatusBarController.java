package org.autoid.pose.app.gui;

import javafx.beans.binding.Bindings;
import javafx.beans.value.ObservableStringValue;
import javafx.fxml.FXML;
import javafx.scene.control.Label;
import javafx.scene.control.Tooltip;
import org.autoid.pose.app.gui.model.FrameResult;

import java.util.List;
import java.util.Locale;
import java.util.stream.Collectors;

/**
 * Status bar: frames/s, per-stage latency, camera and reader state, the last error. It fits a
 * 1280×800 screen: camera and reader show their state word only ("camera: streaming", "reader:
 * connected"), the full text is in each label's tooltip, and the error wraps instead of being cut.
 */
public final class StatusBarController {
    @FXML private Label fpsLabel, stagesLabel, cameraLabel, readerLabel, errorLabel;
    private final javafx.beans.property.StringProperty note = new javafx.beans.property.SimpleStringProperty();

    void init(GuiContext ctx) {
        var m = ctx.model();
        fpsLabel.textProperty().bind(Bindings.createStringBinding(() -> String.format(Locale.ROOT, "%.1f fps", m.framesPerSecondProperty().get()),
                m.framesPerSecondProperty()));
        stagesLabel.textProperty().bind(Bindings.createStringBinding(() -> stages(m.stageTimesProperty().get()), m.stageTimesProperty()));
        shortWithTooltip(cameraLabel, m.cameraStateProperty());
        shortWithTooltip(readerLabel, m.readerStateProperty());
        errorLabel.textProperty().bind(Bindings.createStringBinding(() -> m.getError() != null ? m.getError() : note.get() != null ? note.get() : "",
                m.errorProperty(), note));
        tooltip(errorLabel, errorLabel.textProperty());
        tooltip(stagesLabel, Bindings.createStringBinding(() -> "per-stage latency of the last frame: " + stagesLabel.getText(),
                stagesLabel.textProperty()));
    }

    private static void shortWithTooltip(Label l, ObservableStringValue full) {
        l.textProperty().bind(Bindings.createStringBinding(() -> shortState(full.get()), full));
        tooltip(l, full);
    }

    private static void tooltip(Label l, ObservableStringValue text) {
        Tooltip t = new Tooltip();
        t.textProperty().bind(text);
        l.setTooltip(t);
    }

    /** "reader: CONNECTED (IM5 RFID Reader Ver 9.11 …)" → "reader: connected"; "camera: streaming — sim…" → "camera: streaming". */
    static String shortState(String s) {
        if (s == null) return "";
        String t = s;
        int cut = t.indexOf(" — ");
        if (cut > 0) t = t.substring(0, cut);
        cut = t.indexOf(" (");
        if (cut > 0) t = t.substring(0, cut);
        int colon = t.indexOf(": ");
        if (colon > 0 && t.length() > colon + 2) {
            String word = t.substring(colon + 2);
            if (word.equals(word.toUpperCase(Locale.ROOT))) t = t.substring(0, colon + 2) + word.toLowerCase(Locale.ROOT);
        }
        return t;
    }

    static String stages(List<FrameResult.StageTime> t) {
        if (t == null || t.isEmpty()) return "";
        return t.stream().map(s -> String.format(Locale.ROOT, "%s %.1f", s.name(), s.millis())).collect(Collectors.joining(" · ")) + " ms";
    }

    /** A passing note (e.g. "saved …"), shown while there is no error. */
    void note(String text) { note.set(text); }

    public Label errorLabel() { return errorLabel; }
    public Label fpsLabel() { return fpsLabel; }
    public Label stagesLabel() { return stagesLabel; }
    public Label cameraLabel() { return cameraLabel; }
    public Label readerLabel() { return readerLabel; }
}

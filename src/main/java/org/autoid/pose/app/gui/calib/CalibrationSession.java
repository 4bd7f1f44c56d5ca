package org.autoid.pose.app.gui.calib;

import javafx.beans.property.BooleanProperty;
import javafx.beans.property.ObjectProperty;
import javafx.beans.property.SimpleBooleanProperty;
import javafx.beans.property.SimpleObjectProperty;
import javafx.beans.property.SimpleStringProperty;
import javafx.beans.property.StringProperty;
import javafx.collections.FXCollections;
import javafx.collections.ObservableList;
import org.autoid.pose.core.calib.CameraCalibrator;

import java.util.ArrayList;
import java.util.List;

/**
 * The wizard's observable state (FX thread only): the captured views, the last fit's result or its
 * refusal, whether a job runs. Changing the views drops the result and the refusal, so what can be
 * saved always belongs to the views shown.
 */
public final class CalibrationSession {
    private final ObservableList<CapturedView> views = FXCollections.observableArrayList();
    private final ObjectProperty<CameraCalibrator.Result> result = new SimpleObjectProperty<>(this, "result");
    private final StringProperty refusal = new SimpleStringProperty(this, "refusal");
    private final BooleanProperty busy = new SimpleBooleanProperty(this, "busy");
    private int simulatedCaptures;

    public CalibrationSession() {
        views.addListener((javafx.collections.ListChangeListener<CapturedView>) c -> { result.set(null); refusal.set(null); });
    }

    public ObservableList<CapturedView> views() { return views; }
    public ObjectProperty<CameraCalibrator.Result> resultProperty() { return result; }
    public StringProperty refusalProperty() { return refusal; }
    public BooleanProperty busyProperty() { return busy; }
    public CameraCalibrator.Result result() { return result.get(); }
    public String refusal() { return refusal.get(); }
    public boolean busy() { return busy.get(); }

    /** Which of the simulated sheet's planned placements the next simulated capture takes (counts up). */
    public int nextSimulated() { return simulatedCaptures++; }

    /** Null if a frame of this size may join the views, else why not. */
    public String sizeProblem(int w, int h) {
        if (views.isEmpty()) return null;
        var first = views.get(0).sheet();
        if (first.width() == w && first.height() == h) return null;
        return "this frame is " + w + "×" + h + " but the views so far are " + first.width() + "×" + first.height()
                + ": one calibration needs one image size (remove the views or switch the source back)";
    }

    /** The calibrator's input, named "view 1", "view 2", … as the list shows them. */
    public List<CameraCalibrator.View> calibratorViews() {
        List<CameraCalibrator.View> out = new ArrayList<>(views.size());
        for (int i = 0; i < views.size(); i++) out.add(views.get(i).sheet().toView("view " + (i + 1)));
        return out;
    }

    public void succeeded(CameraCalibrator.Result r) { refusal.set(null); result.set(r); }
    public void refused(String why) { result.set(null); refusal.set(why); }
}

package org.autoid.pose.app.gui;

import javafx.fxml.FXML;
import javafx.scene.canvas.GraphicsContext;
import javafx.scene.control.Button;
import javafx.scene.control.Label;
import javafx.scene.control.ToggleButton;
import org.autoid.pose.app.gui.model.FrameResult;
import org.autoid.pose.app.gui.view.ImageCanvasPane;
import org.autoid.pose.app.gui.view.ImageFit;
import org.autoid.pose.app.gui.view.MarkerOverlay;
import org.autoid.pose.core.autoid.Epc;
import org.autoid.pose.core.autoid.ObjectInfo;
import org.autoid.pose.core.pose.FramePose;
import org.autoid.pose.core.pose.FrameStatus;
import org.autoid.pose.core.vision.MarkerObservation;
import org.autoid.pose.app.gui.model.TrackRow;
import org.autoid.pose.station.TagResult;

import java.util.ArrayList;
import java.util.List;

/**
 * The live view: the camera image fitted into the pane, the detection drawn over it, the pose (or
 * the table's state, or the error) once below it, and pause / step for the classroom.
 */
public final class LiveViewController {
    static final String POSE_OK = "pose-ok", POSE_STATE = "pose-state", POSE_ERROR = "pose-error";

    @FXML private ImageCanvasPane surface;
    @FXML private Label poseLabel, messageLabel, frameLabel;
    @FXML private ToggleButton pauseButton;
    @FXML private Button stepButton;
    private GuiContext ctx;

    void init(GuiContext ctx) {
        this.ctx = ctx;
        surface.setPainter(this::paint);
        ctx.model().frameResultProperty().addListener((o, a, fr) -> show(fr));
        pauseButton.selectedProperty().bindBidirectional(ctx.liveLoop().pausedProperty());
        stepButton.disableProperty().bind(pauseButton.selectedProperty().not());
        pauseButton.textProperty().bind(javafx.beans.binding.Bindings.when(pauseButton.selectedProperty())
                .then("Resume").otherwise("Pause"));
    }

    public ImageCanvasPane surface() { return surface; }
    public Label poseLabel() { return poseLabel; }
    public Label frameLabel() { return frameLabel; }
    public ToggleButton pauseButton() { return pauseButton; }
    public Button stepButton() { return stepButton; }

    /** The EPC the pose is reported for: the first one in the reader field, else the PML's. */
    public String currentEpc() {
        var field = ctx.model().readerField();
        if (!field.isEmpty()) return field.get(0);
        ObjectInfo info = ctx.model().getObjectInfo() != null ? ctx.model().getObjectInfo() : ctx.objectInfo();
        return info.epc().map(Epc::toPureUri).orElse(null);
    }

    @FXML private void onPause() { /* the binding to the live loop does the work */ }

    @FXML private void onStep() { ctx.liveLoop().step(); }

    private void show(FrameResult fr) {
        if (fr == null) return;
        if (surface.getImage() != ctx.model().frameImageProperty().get()) surface.setImage(ctx.model().frameImageProperty().get());
        else surface.repaint();
        FramePose p = fr.pose();
        String kind;
        if (p.status() == FrameStatus.OK) {
            poseLabel.setText(MarkerOverlay.poseText(p.estimate().pose(), currentEpc()));
            kind = POSE_OK;
        } else if (fr.state() != null) {
            poseLabel.setText(fr.state());
            kind = POSE_STATE;
        } else {
            poseLabel.setText("error: " + p.message());
            kind = POSE_ERROR;
        }
        poseLabel.getStyleClass().removeAll(POSE_OK, POSE_STATE, POSE_ERROR);
        poseLabel.getStyleClass().add(kind);
        frameLabel.setText(fr.seq() > 0 ? "frame " + fr.seq() : "frame –");
        messageLabel.setText(fr.source() + (p.status() == FrameStatus.OK && !p.message().isEmpty() ? " — " + p.message() : ""));
    }

    /** The frame's number as shown (0 before the first numbered frame). */
    public long shownFrame() {
        FrameResult fr = ctx.model().getFrameResult();
        return fr == null ? 0 : fr.seq();
    }

    private void paint(GraphicsContext g, ImageFit fit) {
        FrameResult fr = ctx.model().getFrameResult();
        if (fr == null) return;
        MarkerObservation chosen = fr.pose().marker();
        if (fr.detection() != null) for (MarkerObservation m : fr.detection().markers()) {
            if (m != chosen) MarkerOverlay.drawMarker(g, fit, m, false);
        }
        if (chosen != null) MarkerOverlay.drawMarker(g, fit, chosen, true);
        drawTagLabels(g, fit, fr);
        // The pose is written once, below the image (poseLabel), not again over it.
    }

    /** (issue 13) The labels drawn over the markers at the last paint (short EPC · track, or "no EPC"). */
    private List<String> overlayLabels = List.of();

    public List<String> overlayLabels() { return overlayLabels; }

    /**
     * Issue 13: each marker a tag's pose comes from is labelled with the tag's short EPC and track;
     * a marker no tag claims (an ambiguous or unbound track) says "no EPC", so a pose is never shown
     * under a guessed EPC.
     */
    private void drawTagLabels(GraphicsContext g, ImageFit fit, FrameResult fr) {
        List<String> drawn = new ArrayList<>();
        List<MarkerObservation> claimed = new ArrayList<>();
        for (TagResult t : fr.tags()) {
            MarkerObservation m = t.pose() == null ? null : t.pose().marker();
            if (m == null) continue;
            TrackRow row = TrackRow.of(t);
            MarkerOverlay.drawTagLabel(g, fit, m, row.overlayText(), row.bound());
            drawn.add(row.overlayText());
            claimed.add(m);
        }
        if (!fr.tags().isEmpty() && fr.detection() != null) for (MarkerObservation m : fr.detection().markers()) {
            boolean mine = false;
            for (MarkerObservation c : claimed) mine |= Math.hypot(c.u() - m.u(), c.v() - m.v()) < Math.max(2, m.modulePx());
            if (!mine) { MarkerOverlay.drawTagLabel(g, fit, m, "no EPC", false); drawn.add("no EPC"); }
        }
        overlayLabels = List.copyOf(drawn);
    }
}

package org.autoid.pose.app.gui;

import javafx.fxml.FXML;
import javafx.scene.canvas.GraphicsContext;
import javafx.scene.control.Label;
import org.autoid.pose.app.gui.model.FrameResult;
import org.autoid.pose.app.gui.view.ImageCanvasPane;
import org.autoid.pose.app.gui.view.ImageFit;
import org.autoid.pose.app.gui.view.MarkerOverlay;
import org.autoid.pose.core.autoid.Epc;
import org.autoid.pose.core.autoid.ObjectInfo;
import org.autoid.pose.core.pose.FramePose;
import org.autoid.pose.core.pose.FrameStatus;
import org.autoid.pose.core.vision.MarkerObservation;

/** The live view: the camera image fitted into the pane and the detection drawn over it. */
public final class LiveViewController {
    @FXML private ImageCanvasPane surface;
    @FXML private Label poseLabel, messageLabel;
    private GuiContext ctx;

    void init(GuiContext ctx) {
        this.ctx = ctx;
        surface.setPainter(this::paint);
        ctx.model().frameResultProperty().addListener((o, a, fr) -> show(fr));
    }

    public ImageCanvasPane surface() { return surface; }
    public Label poseLabel() { return poseLabel; }

    /** The EPC the pose is reported for: the first one in the reader field, else the PML's. */
    public String currentEpc() {
        var field = ctx.model().readerField();
        if (!field.isEmpty()) return field.get(0);
        ObjectInfo info = ctx.model().getObjectInfo() != null ? ctx.model().getObjectInfo() : ctx.objectInfo();
        return info.epc().map(Epc::toPureUri).orElse(null);
    }

    private void show(FrameResult fr) {
        if (fr == null) return;
        if (surface.getImage() != ctx.model().frameImageProperty().get()) surface.setImage(ctx.model().frameImageProperty().get());
        else surface.repaint();
        FramePose p = fr.pose();
        if (p.status() == FrameStatus.OK) {
            poseLabel.setText(MarkerOverlay.poseText(p.estimate().pose(), currentEpc()));
        } else {
            poseLabel.setText(p.status().word + ": " + p.message());
        }
        messageLabel.setText(fr.source() + " — " + (p.status() == FrameStatus.OK ? p.message() : "no pose"));
    }

    private void paint(GraphicsContext g, ImageFit fit) {
        FrameResult fr = ctx.model().getFrameResult();
        if (fr == null) return;
        MarkerObservation chosen = fr.pose().marker();
        if (fr.detection() != null) for (MarkerObservation m : fr.detection().markers()) {
            if (m != chosen) MarkerOverlay.drawMarker(g, fit, m, false);
        }
        if (chosen != null) MarkerOverlay.drawMarker(g, fit, chosen, true);
        boolean ok = fr.pose().status() == FrameStatus.OK;
        MarkerOverlay.drawLabel(g, fit, ok ? MarkerOverlay.poseText(fr.pose().estimate().pose(), currentEpc())
                : fr.pose().status().word + ": " + fr.pose().message(), ok);
    }
}

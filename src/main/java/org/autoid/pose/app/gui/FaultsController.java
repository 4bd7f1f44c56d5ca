package org.autoid.pose.app.gui;

import javafx.fxml.FXML;
import javafx.scene.control.ToggleButton;

/** The classroom faults panel: one toggle per {@link ClassroomFaults} switch. */
public final class FaultsController {
    @FXML private ToggleButton tagOut, dropReplies, garbleReplies, onsSilent, brokenPml, motionBlur;
    private ClassroomFaults faults;

    void init(GuiContext ctx) {
        faults = ctx.faults();
        tagOut.selectedProperty().bindBidirectional(faults.tagOutProperty());
        dropReplies.selectedProperty().bindBidirectional(faults.dropRepliesProperty());
        garbleReplies.selectedProperty().bindBidirectional(faults.garbleRepliesProperty());
        onsSilent.selectedProperty().bindBidirectional(faults.onsSilentProperty());
        brokenPml.selectedProperty().bindBidirectional(faults.brokenPmlProperty());
        motionBlur.selectedProperty().bindBidirectional(faults.motionBlurProperty());
        // reader and camera faults act on the simulated station only
        for (ToggleButton b : new ToggleButton[] {tagOut, dropReplies, garbleReplies, motionBlur}) {
            b.disableProperty().bind(faults.availableProperty().not());
        }
    }

    @FXML private void onClear() { faults.clearAll(); }

    public ToggleButton tagOut() { return tagOut; }
    public ToggleButton dropReplies() { return dropReplies; }
    public ToggleButton garbleReplies() { return garbleReplies; }
    public ToggleButton onsSilent() { return onsSilent; }
    public ToggleButton brokenPml() { return brokenPml; }
    public ToggleButton motionBlur() { return motionBlur; }
}

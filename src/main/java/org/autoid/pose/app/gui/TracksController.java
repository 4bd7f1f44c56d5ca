package org.autoid.pose.app.gui;

import javafx.beans.property.ReadOnlyStringWrapper;
import javafx.fxml.FXML;
import javafx.scene.control.Label;
import javafx.scene.control.TableColumn;
import javafx.scene.control.TableView;
import org.autoid.pose.app.gui.model.TrackRow;

/**
 * The Tracks panel (issue 13): every tag in the field at the latest frame, the table track its pose
 * comes from, and the binding's rule ({@code bound by module|arrival|zone}) or why there is none
 * (e.g. {@code ambiguous: …}). The rows are the model's ({@link org.autoid.pose.app.gui.model.LiveModel#tracks}),
 * set on the FX thread from the latest frame only.
 */
public final class TracksController {
    @FXML private TableView<TrackRow> tracksTable;
    @FXML private TableColumn<TrackRow, String> epcColumn, trackColumn, bindingColumn;

    void init(GuiContext ctx) {
        epcColumn.setCellValueFactory(c -> new ReadOnlyStringWrapper(c.getValue().epc()));
        trackColumn.setCellValueFactory(c -> new ReadOnlyStringWrapper(c.getValue().trackId() >= 0 ? Long.toString(c.getValue().trackId()) : "–"));
        bindingColumn.setCellValueFactory(c -> new ReadOnlyStringWrapper(c.getValue().binding()));
        tracksTable.setColumnResizePolicy(TableView.CONSTRAINED_RESIZE_POLICY_FLEX_LAST_COLUMN);
        tracksTable.setPlaceholder(new Label("no tag in the field"));
        tracksTable.setItems(ctx.model().tracks());
    }

    public TableView<TrackRow> table() { return tracksTable; }
}

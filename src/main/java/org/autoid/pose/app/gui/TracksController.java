package org.autoid.pose.app.gui;

import javafx.beans.property.ReadOnlyStringWrapper;
import javafx.fxml.FXML;
import javafx.scene.control.Button;
import javafx.scene.control.CheckBox;
import javafx.scene.control.Label;
import javafx.scene.control.Spinner;
import javafx.scene.control.TableColumn;
import javafx.scene.control.TableView;
import org.autoid.pose.app.gui.model.TrackRow;
import org.autoid.pose.core.sim.TableScript;
import org.autoid.pose.station.SimulatedTable;

/**
 * The Tracks panel (issue 13): a row to start the simulated table of several boxes, and every tag in the field at the latest frame, the table track its pose
 * comes from, and the binding's rule ({@code bound by module|arrival|zone}) or why there is none
 * (e.g. {@code ambiguous: …}). The rows are the model's ({@link org.autoid.pose.app.gui.model.LiveModel#tracks}),
 * set on the FX thread from the latest frame only.
 */
public final class TracksController {
    @FXML private TableView<TrackRow> tracksTable;
    @FXML private TableColumn<TrackRow, String> epcColumn, trackColumn, bindingColumn;
    @FXML private Spinner<Integer> boxesSpinner, antennasSpinner;
    @FXML private CheckBox sameClassCheck;
    @FXML private Button useTableButton, placeByHandButton;
    private GuiContext ctx;

    void init(GuiContext ctx) {
        this.ctx = ctx;
        epcColumn.setCellValueFactory(c -> new ReadOnlyStringWrapper(c.getValue().epc()));
        trackColumn.setCellValueFactory(c -> new ReadOnlyStringWrapper(c.getValue().trackId() >= 0 ? Long.toString(c.getValue().trackId()) : "–"));
        bindingColumn.setCellValueFactory(c -> new ReadOnlyStringWrapper(c.getValue().binding()));
        tracksTable.setColumnResizePolicy(TableView.CONSTRAINED_RESIZE_POLICY_FLEX_LAST_COLUMN);
        tracksTable.setPlaceholder(new Label("no tag in the field"));
        tracksTable.setItems(ctx.model().tracks());
    }

    public TableView<TrackRow> table() { return tracksTable; }
    public Spinner<Integer> boxesSpinner() { return boxesSpinner; }
    public Spinner<Integer> antennasSpinner() { return antennasSpinner; }
    public CheckBox sameClassCheck() { return sameClassCheck; }
    public Button useTableButton() { return useTableButton; }
    public Button placeByHandButton() { return placeByHandButton; }

    /**
     * The station on the simulated table ({@code station --sim --boxes N [--same-class] [--antennas N]}):
     * the boxes arrive one by one, then move on the demo script's paths; the antennas' zones are
     * side-by-side strips ({@link SimulatedTable#defaultZones}).
     */
    @FXML private void onUseTable() {
        try {
            var script = TableScript.Options.of(boxesSpinner.getValue(), sameClassCheck.isSelected());
            ctx.model().error(null);
            ctx.useStationTable(script, SimulatedTable.defaultZones(antennasSpinner.getValue()));
        } catch (IllegalArgumentException e) {
            ctx.model().error("simulated table: " + e.getMessage());
        }
    }

    /**
     * (issue 13, point 7) The station on a table whose boxes are placed by hand: the spinner's number of
     * boxes to start with (same class or mixed), at rest; the table view then adds, removes, drags and
     * turns single boxes and sets each one's product.
     */
    @FXML private void onPlaceByHand() {
        try {
            var boxes = org.autoid.pose.station.HandPlacedTable.of(boxesSpinner.getValue(), sameClassCheck.isSelected());
            ctx.model().error(null);
            ctx.usePlacedTable(boxes, SimulatedTable.defaultZones(antennasSpinner.getValue()));
        } catch (IllegalArgumentException e) {
            ctx.model().error("table placed by hand: " + e.getMessage());
        }
    }
}

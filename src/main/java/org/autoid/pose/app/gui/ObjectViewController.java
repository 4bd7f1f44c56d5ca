package org.autoid.pose.app.gui;

import javafx.fxml.FXML;
import javafx.scene.control.Label;
import javafx.scene.control.ListView;
import org.autoid.pose.core.autoid.Epc;
import org.autoid.pose.core.autoid.ObjectInfo;

import java.util.Locale;

/** The object's PML data and the reader field. */
public final class ObjectViewController {
    @FXML private Label nameLabel, epcLabel, dimsLabel;
    @FXML private ListView<String> fieldList;

    void init(GuiContext ctx) {
        show(ctx.objectInfo());
        ctx.model().objectInfoProperty().addListener((o, a, info) -> { if (info != null) show(info); });
        fieldList.setItems(ctx.model().readerField());
        fieldList.setPlaceholder(new Label("no tag in the field"));
    }

    private void show(ObjectInfo info) {
        nameLabel.setText(info.name().orElse("(unnamed object)"));
        epcLabel.setText("EPC " + info.epc().map(Epc::toPureUri).orElse("—"));
        var d = info.dimensions();
        dimsLabel.setText(String.format(Locale.ROOT, "L %.0f × W %.0f × H %.0f mm, module %.1f mm", d.length() * 1000, d.width() * 1000,
                d.height() * 1000, d.module() * 1000));
    }
}

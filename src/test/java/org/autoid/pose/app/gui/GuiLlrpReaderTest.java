package org.autoid.pose.app.gui;

import javafx.stage.Stage;
import org.autoid.pose.adapter.reader.sim.SimTag;
import org.autoid.pose.adapter.reader.sim.llrp.LlrpSimulator;
import org.autoid.pose.station.SimulatedStation;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;
import org.testfx.api.FxRobot;
import org.testfx.framework.junit5.Start;

import java.nio.file.Path;
import java.util.List;

import static org.assertj.core.api.Assertions.assertThat;

/** The devices panel's "LLRP over TCP" reader choice, against the LLRP simulator on loopback TCP. */
class GuiLlrpReaderTest extends GuiTestSupport {
    static final String UNKNOWN = "E20000000000000000000001";
    LlrpSimulator llrp;

    @Start void start(Stage s) { open(s); }

    @AfterEach
    void stopSimulator() {
        if (llrp != null) llrp.close();
    }

    @Test
    void aFolderOfFramesWithAnLlrpReader(FxRobot robot) throws Exception {
        llrp = new LlrpSimulator();
        llrp.setTags(List.of(SimTag.of(SimulatedStation.SAMPLE_EPC_HEX, 1), SimTag.of(UNKNOWN, 1)));
        int port = llrp.listenTcp(0).port();
        DevicesController d = window.controller().devices();
        assertThat(fx(() -> d.readerChoice().getItems())).contains(DevicesController.READER_LLRP);
        fxRun(() -> {
            d.readerChoice().getSelectionModel().select(DevicesController.READER_LLRP);
            d.readerField().getEditor().setText("127.0.0.1:" + port);
            d.folderRadio().setSelected(true);
            d.folderField().setText(Path.of("samples").toAbsolutePath().toString());
        });
        click(robot, d.useButton());
        waitUntil("both tags from the LLRP reader in the reader view", 30, () -> window.context().model().readerField()
                .containsAll(List.of("urn:epc:id:gid:95100000.12345.1", UNKNOWN + " (unknown scheme)")));
        waitUntil("the reader state says connected", 10, () -> String.valueOf(window.context().model().readerStateProperty().get())
                .toLowerCase(java.util.Locale.ROOT).contains("connected"));
        assertThat(llrp.connections()).hasSize(1);
    }
}

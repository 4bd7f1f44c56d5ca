package org.autoid.pose.app.gui;

import javafx.stage.Stage;
import org.junit.jupiter.api.Test;
import org.testfx.framework.junit5.Start;

import java.util.List;

import static org.assertj.core.api.Assertions.assertThat;

/** The Site tab: the demo (embedded broker, four simulated stations) live in the window, then disconnected. */
class GuiSiteTest extends GuiTestSupport {
    @Start void start(Stage s) {
        open(s);
    }

    @Test
    void theDemoSiteShowsItsStationsOnlineAndEveryBoxWithItsEpc() throws Exception {
        fxRun(() -> window.controller().tabs().getSelectionModel().select(window.controller().siteTab()));
        SiteController site = fx(() -> window.controller().site());
        fxRun(() -> {
            site.brokerField().setText("");
            site.connectButton().fire();
        });
        waitUntil("four stations online and boxes in the list", 120, () -> site.aggregator() != null
                && site.aggregator().stations().values().stream().filter(st -> st.online()).count() == SiteController.DEMO_STATIONS
                && !site.boxesList().getItems().isEmpty());
        assertThat(fx(() -> site.stationsLabel().getText())).startsWith("Stations: " + SiteController.DEMO_STATIONS + " online");
        List<String> rows = fx(() -> List.copyOf(site.boxesList().getItems()));
        assertThat(rows).allMatch(r -> r.startsWith("urn:epc:id:gid:95100000.12345.")).allMatch(r -> r.contains("(st0"));
        assertThat(fx(() -> site.aggregator().stations().get("st001").pose())).as("the station's site pose from its status").isNotNull();
        waitUntil("several boxes drawn", 60, () -> site.boxesList().getItems().size() >= 2);
        shootSmall(stage.getScene(), "gui-site.png");
        waitUntil("the button says Disconnect", 60, () -> site.connectButton().getText().equals("Disconnect"));
        fxRun(() -> site.connectButton().fire());
        waitUntil("disconnected", 60, () -> site.connectButton().getText().equals("Connect") && site.aggregator() == null);
    }
}

package org.autoid.pose.app.gui;

import javafx.stage.Stage;
import org.autoid.pose.adapter.camera.MjpegTestServer;
import org.autoid.pose.adapter.image.Jpeg;
import org.autoid.pose.app.gui.feed.SimulatedFeed;
import org.autoid.pose.app.gui.feed.SimulatedFeed.BoxPlacement;
import org.autoid.pose.app.gui.feed.StationFeed;
import org.autoid.pose.app.gui.model.FrameResult;
import org.autoid.pose.core.geometry.CameraParams;
import org.autoid.pose.core.geometry.Pose;
import org.autoid.pose.core.geometry.Side;
import org.autoid.pose.core.pose.FrameStatus;
import org.autoid.pose.core.sim.RenderedScene;
import org.autoid.pose.core.sim.SceneRenderer;
import org.autoid.pose.core.sim.SceneSpec;
import org.autoid.pose.core.sim.SceneSuites;
import org.junit.jupiter.api.Test;
import org.testfx.api.FxRobot;
import org.testfx.framework.junit5.Start;

import java.net.ServerSocket;
import java.util.List;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

/** The window on the live station (simulated rig): pose and side against the placement; a bad MJPEG URL. */
class GuiStationTest extends GuiTestSupport {
    @Start void start(Stage s) { open(s); }

    @Override protected GuiOptions options() {
        return super.options().withStart(new BoxPlacement(Side.FRONT, 0.06, 0.01, 40));
    }

    private void use(FxRobot robot, Runnable select) {
        fxRun(select);
        click(robot, window.controller().devices().useButton());
    }

    /** Waits for a station frame with a pose of side {@code side} up and returns that frame (not a later one). */
    private FrameResult waitForStationPose(String what, int side) {
        java.util.concurrent.atomic.AtomicReference<FrameResult> seen = new java.util.concurrent.atomic.AtomicReference<>();
        waitForFrame(what, 15, f -> { if (fromStation(f, side)) { seen.set(f); return true; } return false; });
        return seen.get();
    }

    private static boolean fromStation(FrameResult f, int side) {
        return f.source().equals("simulator") && f.truth() != null && f.pose().status() == FrameStatus.OK
                && f.pose().estimate().pose().sideUp().number == side;
    }

    @Test
    void theStationOnTheSimulatedRigShowsThePoseWithTheRightSide(FxRobot robot) {
        // the default window runs the station; choosing the simulator again rebuilds it
        assertThat(fx(() -> window.context().feed())).isInstanceOf(StationFeed.class);
        waitForStationPose("a first station pose", 3);
        DevicesController d = window.controller().devices();
        Object first = fx(() -> window.context().feed());
        use(robot, () -> d.simRadio().setSelected(true));
        assertThat(fx(() -> window.context().feed())).isNotSameAs(first);
        assertThat(fx(() -> window.context().feed())).isInstanceOf(StationFeed.class);
        assertThat(fx(() -> window.context().simulatedProperty().get())).isTrue();
        FrameResult fr = waitForStationPose("a station pose with side 3 up", 3);
        Pose p = fr.pose().estimate().pose();
        assertThat(p.sideUp().number).isEqualTo(fr.truth().sideUp()).isEqualTo(Side.FRONT.number);
        assertThat(p.centre().x()).isCloseTo(0.06, within(0.004));
        assertThat(p.centre().y()).isCloseTo(0.01, within(0.004));
        // the reader view shows the simulated reader's field, the PML came through the embedded ONS table
        waitUntil("the tag in the reader view", 10, () -> window.context().model().readerField().contains("urn:epc:id:gid:95100000.12345.1"));
        assertThat(fx(() -> window.context().model().objectInfoProperty().get())).isNotNull();
        assertThat(fx(() -> window.controller().status().stagesLabel().getText())).contains("wait").contains("label").contains("pose");
        // the table view's moves reach the station: another side up, outside the field → the tag departs
        fxRun(() -> window.context().moveBox(new BoxPlacement(Side.TOP, 0.05, -0.01, 10)));
        FrameResult top = waitForStationPose("a station pose with side 1 up", 1);
        assertThat(top.pose().estimate().pose().centre().y()).isCloseTo(-0.01, within(0.004));
        double far = SimulatedFeed.FIELD.x() + SimulatedFeed.FIELD.radius() + 0.02;
        fxRun(() -> window.context().moveBox(new BoxPlacement(Side.TOP, far, 0, 0)));
        waitUntil("the tag leaves the reader view", 10, () -> window.context().model().readerField().isEmpty());
    }

    /** The simulator renders through the paper's rig; the station solves with the camera settings, so a wrong camera shows. */
    @Test
    void theSimulatedStationSolvesWithTheAppliedCamera() {
        waitForStationPose("a first station pose", 3);
        CameraParams rig = fx(() -> window.context().cameraProperty().get());
        CameraParams wrong = CameraParams.of(rig.width(), rig.height(), rig.heightM() + 0.03, rig.fovXDeg(), rig.fovYDeg(),
                rig.tiltXDeg(), rig.tiltYDeg(), rig.lensK());
        fxRun(() -> window.context().applyCamera(wrong));
        // 3 cm too high a camera puts the box ≈ 6 % further out: x 0.06 → ≈ 0.064
        waitForFrame("a pose solved with the 3 cm too high camera", 15, f -> fromStation(f, 3)
                && f.pose().estimate().pose().centre().x() > 0.062);
        fxRun(() -> window.context().applyCamera(rig));
        FrameResult back = waitForStationPose("a pose with the right camera again", 3);
        waitForFrame("a pose solved with the rig again", 15, f -> fromStation(f, 3)
                && Math.abs(f.pose().estimate().pose().centre().x() - 0.06) < 0.001);
        assertThat(back.truth().sideUp()).isEqualTo(Side.FRONT.number);
    }

    /** New camera settings reach a running MJPEG station: it is opened again and solves with them. */
    @Test
    void newCameraSettingsRestartAnMjpegStation(FxRobot robot) throws Exception {
        waitForPose(15);
        RenderedScene scene = SceneRenderer.render(SceneSpec.builder().box(SceneSuites.paperBox())
                .resting(Side.FRONT, 0.06, 0.01, 40).noiseSigma(2).blurSigma(0.5).seed(1).build());
        try (MjpegTestServer server = new MjpegTestServer(List.of(Jpeg.encode(scene.image(), 95)), 100)) {
            DevicesController d = window.controller().devices();
            use(robot, () -> { d.mjpegRadio().setSelected(true); d.mjpegField().setText(server.uri().toString()); });
            waitForFrame("a pose from the MJPEG stream", 15, f -> !f.source().equals("simulator") && f.pose().status() == FrameStatus.OK
                    && Math.abs(f.pose().estimate().pose().centre().x() - 0.06) < 0.001);
            Object before = fx(() -> window.context().feed());
            CameraParams rig = fx(() -> window.context().cameraProperty().get());
            fxRun(() -> window.context().applyCamera(CameraParams.of(rig.width(), rig.height(), rig.heightM() + 0.03, rig.fovXDeg(),
                    rig.fovYDeg(), rig.tiltXDeg(), rig.tiltYDeg(), rig.lensK())));
            assertThat(fx(() -> window.context().feed())).isNotSameAs(before).isInstanceOf(StationFeed.class);
            waitForFrame("a pose solved with the new camera", 15, f -> !f.source().equals("simulator") && f.pose().status() == FrameStatus.OK
                    && f.pose().estimate().pose().centre().x() > 0.062);
            assertThat(server.connections()).as("stream opened again").isGreaterThanOrEqualTo(2);
            use(robot, () -> d.simRadio().setSelected(true));
        }
    }

    @Test
    void aBadMjpegUrlShowsAClearErrorAndTheWindowStaysResponsive(FxRobot robot) throws Exception {
        waitForPose(15);
        int port;
        try (ServerSocket s = new ServerSocket(0)) { port = s.getLocalPort(); }
        String url = "http://127.0.0.1:" + port + "/none";
        DevicesController d = window.controller().devices();
        use(robot, () -> { d.mjpegRadio().setSelected(true); d.mjpegField().setText(url); });
        waitUntil("the MJPEG error in the devices panel", 10, () -> {
            String e = d.sourceError().getText();
            return e != null && e.startsWith("camera source: ") && e.contains("127.0.0.1:" + port);
        });
        String err = fx(() -> d.sourceError().getText());
        assertThat(err).doesNotContain("Exception").doesNotContain("\tat ");
        assertThat(fx(() -> window.controller().status().errorLabel().getText())).contains("127.0.0.1:" + port);
        assertThat(fx(() -> window.context().simulatedProperty().get())).isFalse();
        // not an http URL: refused at once
        use(robot, () -> d.mjpegField().setText("ftp:/x"));
        waitUntil("the bad-URL error", 5, () -> String.valueOf(window.context().model().getError()).contains("is not an MJPEG URL"));
        // back to the simulator: frames flow again
        use(robot, () -> d.simRadio().setSelected(true));
        waitForFrame("simulator frames again", 15, f -> f.source().equals("simulator") && f.pose().status() == FrameStatus.OK);
        assertThat(fx(() -> window.context().feed())).isInstanceOf(StationFeed.class);
        // the renderer without the station is still a choice
        use(robot, () -> d.rendererRadio().setSelected(true));
        assertThat(fx(() -> window.context().feed())).isInstanceOf(SimulatedFeed.class);
        waitForFrame("renderer frames", 15, f -> f.source().equals("simulator") && f.pose().status() == FrameStatus.OK);
    }
}

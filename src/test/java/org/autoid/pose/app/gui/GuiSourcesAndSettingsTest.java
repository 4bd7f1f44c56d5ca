package org.autoid.pose.app.gui;

import javafx.stage.Stage;
import org.autoid.pose.adapter.files.CameraFile;
import org.autoid.pose.app.gui.model.FrameResult;
import org.autoid.pose.core.geometry.CameraParams;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.testfx.api.FxRobot;
import org.testfx.framework.junit5.Start;

import java.nio.file.Files;
import java.nio.file.Path;

import static org.assertj.core.api.Assertions.assertThat;

/** Camera source switching (folder, bad folder) and the camera settings panel's file round trip. */
class GuiSourcesAndSettingsTest extends GuiTestSupport {
    @Start void start(Stage s) { open(s); }

    private void chooseFolder(FxRobot robot, String path) {
        DevicesController d = window.controller().devices();
        fxRun(() -> { d.folderRadio().setSelected(true); d.folderField().setText(path); });
        click(robot, d.useButton());
    }

    @Test
    void aFolderOfFramesIsShown(FxRobot robot) {
        waitForPose(15);
        chooseFolder(robot, Path.of("samples").toAbsolutePath().toString());
        FrameResult fr = waitForFrame("a frame from the samples folder", 15, f -> f.source().endsWith(".png"));
        assertThat(fr.source()).startsWith("scene_");
        assertThat(fr.frame().width).isEqualTo(320);
        waitUntil("the camera state names the folder", 5, () -> window.context().model().getCameraState().contains("samples"));
        assertThat(fx(() -> window.context().simulatedProperty().get())).isFalse();
        assertThat(fx(() -> window.controller().live().surface().getImage().getWidth())).isEqualTo(320);
        // the nominal sample frames give poses
        waitForFrame("a pose from a sample frame", 15, f -> f.source().endsWith(".png") && f.pose().status() == org.autoid.pose.core.pose.FrameStatus.OK);
        // the frames run through the station: the (simulated) reader's tag and the PML through ONS
        assertThat(fx(() -> window.context().feed())).isInstanceOf(org.autoid.pose.app.gui.feed.StationFeed.class);
        waitUntil("the sample tag in the reader view", 10, () -> window.context().model().readerField().contains("urn:epc:id:gid:95100000.12345.1"));
    }

    @Test
    void aBadFolderShowsAClearErrorInTheWindow(FxRobot robot, @TempDir Path empty) {
        waitForPose(15);
        chooseFolder(robot, "/no/such/folder-of-frames");
        waitUntil("the error in the devices panel", 5, () -> window.controller().devices().sourceError().getText() != null
                && window.controller().devices().sourceError().getText().contains("/no/such/folder-of-frames does not exist"));
        assertThat(fx(() -> window.controller().status().errorLabel().getText())).contains("does not exist");
        chooseFolder(robot, empty.toString());
        waitUntil("the empty-folder error", 5, () -> String.valueOf(window.context().model().getError()).contains("holds no PNG, JPEG or BMP images"));
        // back to the simulator: the error clears once frames flow
        fxRun(() -> { window.controller().devices().simRadio().setSelected(true); window.context().model().error(null); window.context().useSimulator(); });
        waitForFrame("simulator frames again", 15, f -> f.source().equals("simulator"));
    }

    @Test
    void cameraSettingsRoundTripThroughAFile(@TempDir Path dir) throws Exception {
        CameraSettingsController cam = window.controller().camera();
        Path file = dir.resolve("camera.json");
        fxRun(() -> { cam.field("height_m").setText("0.6"); cam.field("tilt_x_deg").setText("3.5"); cam.field("lens_k").setText("-0.02"); });
        assertThat(fx(() -> cam.save(file))).isTrue();
        CameraParams saved = CameraFile.read(file);
        assertThat(saved.heightM()).isEqualTo(0.6);
        assertThat(saved.tiltXDeg()).isEqualTo(3.5);
        assertThat(saved.lensK()).isEqualTo(-0.02);
        fxRun(() -> { cam.field("height_m").setText("0.9"); cam.field("tilt_x_deg").setText("0"); });
        assertThat(fx(() -> cam.load(file))).isTrue();
        assertThat(fx(() -> cam.field("height_m").getText())).isEqualTo("0.6");
        assertThat(fx(() -> cam.field("tilt_x_deg").getText())).isEqualTo("3.5");
        assertThat(fx(() -> window.context().cameraProperty().get())).isEqualTo(saved);
        // invalid values: CameraParams' message in the window, nothing applied
        fxRun(() -> cam.field("fov_x_deg").setText("200"));
        assertThat(fx(cam::apply)).isFalse();
        assertThat(fx(() -> cam.message().getText())).contains("fov_x_deg must be in (0, 180) (was 200.0)");
        fxRun(() -> cam.field("width").setText("abc"));
        assertThat(fx(cam::apply)).isFalse();
        assertThat(fx(() -> cam.message().getText())).contains("width must be a whole number (was 'abc')");
        assertThat(fx(() -> window.context().cameraProperty().get())).isEqualTo(saved);
        Files.writeString(dir.resolve("bad.json"), "{\"width\": 1}");
        assertThat(fx(() -> cam.load(dir.resolve("bad.json")))).isFalse();
        assertThat(fx(() -> cam.message().getText())).startsWith("camera: ");
    }
}

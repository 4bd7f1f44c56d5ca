package org.autoid.pose.app.gui;

import javafx.application.Platform;
import javafx.stage.Stage;
import org.autoid.pose.app.gui.model.FrameResult;
import org.autoid.pose.app.gui.model.LiveModel;
import org.autoid.pose.app.gui.view.ImageFit;
import org.autoid.pose.core.geometry.CameraParams;
import org.autoid.pose.core.pose.FramePose;
import org.autoid.pose.core.vision.image.RgbU8;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.extension.ExtendWith;
import org.testfx.framework.junit5.ApplicationExtension;
import org.testfx.framework.junit5.Start;
import org.testfx.util.WaitForAsyncUtils;

import java.util.List;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

/** The model coalesces: a busy FX thread sees only the latest frame, through one pending update. */
@ExtendWith(ApplicationExtension.class)
class LiveModelTest {
    @Start void start(Stage s) { }

    private static FrameResult frame(int n) {
        RgbU8 f = new RgbU8(4, 3);
        f.set(0, 0, n, 0, 0);
        return new FrameResult(f, CameraParams.paperRig(), null, FramePose.error("frame " + n), List.of(), "f" + n, null);
    }

    @Test
    void aBacklogCollapsesToTheLatestFrame() throws Exception {
        LiveModel m = new LiveModel();
        CountDownLatch hold = new CountDownLatch(1), held = new CountDownLatch(1);
        Platform.runLater(() -> { held.countDown(); try { hold.await(5, TimeUnit.SECONDS); } catch (InterruptedException ignored) { } });
        held.await(5, TimeUnit.SECONDS);
        for (int i = 1; i <= 200; i++) { m.accept(frame(i)); m.cameraState("state " + i); }
        hold.countDown();
        WaitForAsyncUtils.waitForFxEvents();
        long shown = WaitForAsyncUtils.asyncFx(() -> m.framesShownProperty().get()).get();
        assertThat(shown).isEqualTo(1);
        assertThat(WaitForAsyncUtils.asyncFx(() -> m.getFrameResult().source()).get()).isEqualTo("f200");
        assertThat(WaitForAsyncUtils.asyncFx(m::getCameraState).get()).isEqualTo("state 200");
        // the image holds the last frame's pixels (one bulk write)
        int argb = WaitForAsyncUtils.asyncFx(() -> m.frameImageProperty().get().getPixelReader().getArgb(0, 0)).get();
        assertThat((argb >> 16) & 0xFF).isEqualTo(200);
        assertThat(m.framesAccepted()).isEqualTo(200);
    }

    @Test
    void imageFitKeepsTheRatioAndCentres() {
        ImageFit wide = ImageFit.of(320, 240, 1000, 300);
        assertThat(wide.scale()).isEqualTo(1.25);
        assertThat(wide.offsetX()).isCloseTo(300, within(1e-9));
        assertThat(wide.offsetY()).isEqualTo(0);
        assertThat(wide.x(320)).isCloseTo(700, within(1e-9));
        ImageFit tall = ImageFit.of(320, 240, 640, 1000);
        assertThat(tall.scale()).isEqualTo(2);
        assertThat(tall.offsetY()).isCloseTo(260, within(1e-9));
        assertThat(tall.u(tall.x(123.4))).isCloseTo(123.4, within(1e-9));
    }
}

package org.autoid.pose.app.gui;

import javafx.stage.Stage;
import org.autoid.pose.adapter.camera.GstTesting;
import org.autoid.pose.adapter.camera.RtspTestServer;
import org.autoid.pose.adapter.image.ImageFiles;
import org.autoid.pose.core.geometry.Side;
import org.autoid.pose.core.pose.FrameStatus;
import org.autoid.pose.core.sim.RenderedScene;
import org.autoid.pose.core.sim.SceneRenderer;
import org.autoid.pose.core.sim.SceneSpec;
import org.autoid.pose.core.sim.SceneSuites;
import org.autoid.pose.testing.Tools;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.testfx.api.FxRobot;
import org.testfx.framework.junit5.Start;

import java.nio.file.Path;

import static org.assertj.core.api.Assertions.assertThat;

/** The window's camera choices for IP cameras and GStreamer: an RTSP URL and a pipeline, each giving the rendered box's pose. */
class GuiIpCameraTest extends GuiTestSupport {
    @TempDir
    Path dir;

    @Start void start(Stage s) { open(s); }

    private void use(FxRobot robot, Runnable select) {
        fxRun(select);
        click(robot, window.controller().devices().useButton());
    }

    private static boolean poseNear(org.autoid.pose.app.gui.model.FrameResult f, double x) {
        return !f.source().equals("simulator") && f.pose().status() == FrameStatus.OK
                && Math.abs(f.pose().estimate().pose().centre().x() - x) < 0.001;
    }

    @Test
    void anRtspUrlAndAPipelineAreCameraChoices(FxRobot robot) throws Exception {
        GstTesting.requireGstreamer("rtspsrc", "openh264enc", "avdec_h264", "pngdec", "multifilesrc");
        waitForPose(60);
        RenderedScene scene = SceneRenderer.render(SceneSpec.builder().box(SceneSuites.paperBox())
                .resting(Side.FRONT, 0.06, 0.01, 40).noiseSigma(2).blurSigma(0.5).seed(1).build());
        Path png = dir.resolve("f000.png");
        ImageFiles.write(scene.image(), png);
        DevicesController d = window.controller().devices();
        String launch = "( multifilesrc location=" + png + " loop=true caps=image/png,framerate=10/1 ! pngdec ! videoconvert"
                + " ! video/x-raw,format=I420 ! openh264enc bitrate=4000000 ! h264parse ! rtph264pay name=pay0 pt=96 config-interval=1 )";
        try (RtspTestServer srv = RtspTestServer.start(Tools.freeTcpPort(), "/live", launch, null, dir.resolve("rtsp.log"))) {
            use(robot, () -> { d.mjpegRadio().setSelected(true); d.mjpegField().setText(srv.uri().toString()); });
            waitForFrame("a pose from the RTSP stream", 60, f -> poseNear(f, 0.06));
            assertThat(fx(() -> window.context().model().getError())).isNull();
        }
        use(robot, () -> { d.pipelineRadio().setSelected(true); d.pipelineField().setText("multifilesrc location=" + png
                + " loop=true caps=image/png,framerate=10/1 ! pngdec"); });
        assertThat(fx(() -> d.pipelineField().isVisible())).isTrue();
        waitForFrame("a pose from the GStreamer pipeline", 60, f -> poseNear(f, 0.06));
        // an element GStreamer does not have: one line naming the Debian packages, the window goes on
        use(robot, () -> d.pipelineField().setText("nosuchcamerasrc"));
        waitUntil("the missing-element error", 60, () -> String.valueOf(window.context().model().getError()).contains("gstreamer1.0-plugins-good"));
        use(robot, () -> d.simRadio().setSelected(true));
        waitForFrame("simulator frames again", 60, f -> f.source().equals("simulator") && f.pose().status() == FrameStatus.OK);
    }
}

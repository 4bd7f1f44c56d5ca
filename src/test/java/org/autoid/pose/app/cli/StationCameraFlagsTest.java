package org.autoid.pose.app.cli;

import com.fasterxml.jackson.databind.JsonNode;
import org.autoid.pose.adapter.camera.GstTesting;
import org.autoid.pose.adapter.camera.MjpegTestServer;
import org.autoid.pose.adapter.camera.RtspTestServer;
import org.autoid.pose.adapter.image.ImageFiles;
import org.autoid.pose.adapter.image.Jpeg;
import org.autoid.pose.core.geometry.Side;
import org.autoid.pose.core.sim.RenderedScene;
import org.autoid.pose.core.sim.SceneRenderer;
import org.autoid.pose.core.sim.SceneSpec;
import org.autoid.pose.station.SimulatedStation;
import org.autoid.pose.testing.Tools;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.PosixFilePermissions;
import java.util.List;

import static org.assertj.core.api.Assertions.assertThat;
import static org.autoid.pose.app.cli.StationCliTest.lines;
import static org.autoid.pose.app.cli.StationCliTest.run;

/** The station's camera flags of issue 20: --camera-url (http and rtsp; --mjpeg its alias), --camera-pipeline, --camera-credentials, --rtsp-transport. */
class StationCameraFlagsTest {
    @TempDir
    Path dir;
    RenderedScene scene;
    Path png;

    @BeforeEach
    void render() throws Exception {
        SceneSpec s = SimulatedStation.scene(320, 240, 1).toBuilder().resting(Side.TOP, 0.05, 0.02, 75).build();
        scene = SceneRenderer.render(s);
        png = dir.resolve("f000.png");
        ImageFiles.write(scene.image(), png);
    }

    private void assertPoses(StationCliTest.Run r, String source) throws Exception {
        assertThat(r.code()).as(r.err()).isZero();
        List<JsonNode> ok = lines(r.out()).stream().filter(n -> n.get("status").asText().equals("ok")).toList();
        // the first frames come while the sample box's ONS/PML lookup runs (lookup-pending; seconds on a loaded
        // machine, JAXB's first use): 120 frames at 10 a second leave it 12 s
        assertThat(ok).as(r.err() + lines(r.out()).stream().map(n -> n.get("status").asText()).toList()).isNotEmpty();
        for (JsonNode n : ok) {
            assertThat(n.get("image").asText()).startsWith(source);
            assertThat(n.get("x_m").asDouble()).isCloseTo(scene.truth().pose().centre().x(), org.assertj.core.data.Offset.offset(0.001));
            assertThat(n.get("latency_ms").asDouble()).isGreaterThanOrEqualTo(0);
        }
    }

    @Test
    void cameraUrlForMjpegAndTheOldMjpegFlag() throws Exception {
        try (MjpegTestServer server = new MjpegTestServer(List.of(Jpeg.encode(scene.image(), 95)), 100)) {
            assertPoses(run("--station", "--camera-url", server.uri().toString(), "--count", "120", "--quiet"), "mjpeg http://127.0.0.1");
            assertPoses(run("--station", "--mjpeg", server.uri().toString(), "--count", "120", "--quiet"), "mjpeg http://127.0.0.1");
        }
    }

    @Test
    void cameraUrlForRtspOverUdpAndAPipeline() throws Exception {
        GstTesting.requireGstreamer("rtspsrc", "openh264enc", "avdec_h264", "pngdec", "multifilesrc");
        String launch = "( multifilesrc location=" + png + " loop=true caps=image/png,framerate=10/1 ! pngdec ! videoconvert"
                + " ! video/x-raw,format=I420 ! openh264enc bitrate=4000000 ! h264parse ! rtph264pay name=pay0 pt=96 config-interval=1 )";
        try (RtspTestServer srv = RtspTestServer.start(Tools.freeTcpPort(), "/live", launch, null, dir.resolve("rtsp.log"))) {
            assertPoses(run("--station", "--camera-url", srv.uri().toString(), "--rtsp-transport", "udp", "--count", "120", "--quiet"),
                    "rtsp " + srv.uri() + " (udp)");
        }
        assertPoses(run("--station", "--camera-pipeline", "multifilesrc location=" + png + " loop=true caps=image/png,framerate=10/1 ! pngdec ! identity sync=true",
                "--count", "120", "--quiet"), "gstreamer multifilesrc");
    }

    @Test
    void badCameraArgumentsAreOneLineAndExit2() throws Exception {
        StationCliTest.Run r = run("--station", "--camera-url", "rtsp://127.0.0.1:9/x", "--rtsp-transport", "carrier-pigeon");
        assertThat(r.code()).isEqualTo(2);
        assertThat(r.err()).contains("--rtsp-transport is tcp or udp");
        Path open = dir.resolve("cam.cred");
        Files.writeString(open, "operator:s3cret\n");
        Files.setPosixFilePermissions(open, PosixFilePermissions.fromString("rw-r--r--"));
        r = run("--station", "--camera-url", "http://127.0.0.1:9/x", "--camera-credentials", open.toString());
        assertThat(r.code()).isEqualTo(2);
        assertThat(r.err()).contains("chmod 600").doesNotContain("s3cret");
        r = run("--station", "--camera-url", "ftp://127.0.0.1/x");
        assertThat(r.code()).isEqualTo(2);
        assertThat(r.err()).contains("http(s)://").contains("rtsp(s)://");
        r = run("--station", "--camera-url", "http://127.0.0.1:9/x", "--camera-pipeline", "videotestsrc");
        assertThat(r.code()).isEqualTo(2);
    }
}

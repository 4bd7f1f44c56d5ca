package org.autoid.pose.adapter.camera;

import org.autoid.pose.adapter.image.ImageFiles;
import org.autoid.pose.core.geometry.Side;
import org.autoid.pose.core.sim.SceneRenderer;
import org.autoid.pose.core.sim.SceneSpec;
import org.autoid.pose.core.sim.SceneSuites;
import org.autoid.pose.testing.Tools;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

/** The GStreamer source against a real RTSP server (GStreamer's, in a child process) on loopback. */
class GstFrameSourceTest {
    @TempDir
    static Path dir;
    static Path frames;
    final List<AutoCloseable> open = new ArrayList<>();

    @BeforeAll
    static void render() throws Exception {
        frames = dir.resolve("frames");
        java.nio.file.Files.createDirectories(frames);
        for (int i = 0; i < 3; i++) {
            SceneSpec s = SceneSpec.builder().box(SceneSuites.paperBox()).resting(Side.TOP, 0.04 + 0.01 * i, 0.01, 20 * i).build();
            ImageFiles.write(SceneRenderer.render(s).image(), frames.resolve(String.format("f%03d.png", i)));
        }
    }

    @AfterEach
    void tearDown() throws Exception {
        for (AutoCloseable c : open) c.close();
    }

    static String h264(Path frames) {
        return "( multifilesrc location=" + frames.resolve("f%03d.png") + " loop=true caps=image/png,framerate=10/1 ! pngdec ! videoconvert"
                + " ! video/x-raw,format=I420 ! openh264enc bitrate=4000000 ! h264parse ! rtph264pay name=pay0 pt=96 config-interval=1 )";
    }

    private RtspTestServer server(String launch, String[] creds) throws Exception {
        RtspTestServer s = RtspTestServer.start(Tools.freeTcpPort(), "/live", launch, creds, dir.resolve("rtsp-" + open.size() + ".log"));
        open.add(s);
        return s;
    }

    private GstFrameSource source(GstFrameSource s) {
        open.add(s);
        return s;
    }

    @Test
    void h264OverTcpAndUdp() throws Exception {
        GstTesting.requireGstreamer("rtspsrc", "openh264enc", "avdec_h264", "pngdec", "multifilesrc");
        RtspTestServer srv = server(h264(frames), null);
        for (GstFrameSource.Transport t : List.of(GstFrameSource.Transport.TCP, GstFrameSource.Transport.UDP)) {
            GstFrameSource src = source(GstFrameSource.rtsp(srv.uri(), null, t));
            long last = 0;
            for (int i = 0; i < 5; i++) {
                Frame f = src.grab();
                assertThat(f.image().width).isEqualTo(320);
                assertThat(f.image().height).isEqualTo(240);
                assertThat(f.seq()).isGreaterThan(last);
                assertThat(f.captureNanos()).isLessThanOrEqualTo(System.nanoTime());
                last = f.seq();
            }
            src.close();
        }
    }
}

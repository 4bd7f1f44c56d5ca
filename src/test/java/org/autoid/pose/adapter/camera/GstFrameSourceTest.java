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

import java.net.URI;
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

    @Test
    void h265AndMjpegOverRtsp() throws Exception {
        GstTesting.requireGstreamer("rtspsrc", "x265enc", "avdec_h265", "jpegenc", "rtpjpegpay", "pngdec", "multifilesrc");
        String src = "( multifilesrc location=" + frames.resolve("f%03d.png") + " loop=true caps=image/png,framerate=10/1 ! pngdec ! videoconvert ! video/x-raw,format=I420 ! ";
        for (String enc : List.of("x265enc speed-preset=ultrafast tune=zerolatency bitrate=4000 ! h265parse ! rtph265pay name=pay0 pt=96 config-interval=1 )",
                "jpegenc quality=92 ! rtpjpegpay name=pay0 pt=26 )")) {
            RtspTestServer srv = server(src + enc, null);
            GstFrameSource s = source(GstFrameSource.rtsp(srv.uri(), null, GstFrameSource.Transport.TCP));
            for (int i = 0; i < 3; i++) assertThat(s.grab().image().width).as(enc).isEqualTo(320);
            s.close();
            srv.kill();
        }
    }

    @Test
    void aKilledServerIsLostThenReconnectedWhenItIsBack() throws Exception {
        GstTesting.requireGstreamer("rtspsrc", "openh264enc", "avdec_h264", "pngdec", "multifilesrc");
        int port = Tools.freeTcpPort();
        RtspTestServer srv = RtspTestServer.start(port, "/live", h264(frames), null, dir.resolve("kill-1.log"));
        open.add(srv);
        GstFrameSource src = source(GstFrameSource.rtsp(srv.uri(), null, GstFrameSource.Transport.TCP, 100,
                Duration.ofSeconds(10), Duration.ofSeconds(2), Duration.ofMillis(100), Duration.ofMillis(800)));
        long last = 0;
        for (int i = 0; i < 3; i++) last = src.grab().seq();
        srv.kill();
        List<FrameSourceException> failures = new ArrayList<>();
        Frame back = null;
        long deadline = System.nanoTime() + Duration.ofSeconds(90).toNanos();
        boolean restarted = false;
        while (back == null && System.nanoTime() < deadline) {
            try {
                Frame f = src.grab();
                if (restarted) back = f;
                else last = f.seq(); // frames still in flight when the kill landed
            } catch (FrameSourceException e) {
                failures.add(e);
                assertThat(e.kind()).as(e.getMessage()).isEqualTo(FrameSourceException.Kind.LOST);
                if (!restarted && failures.size() >= 2) {
                    open.add(RtspTestServer.start(port, "/live", h264(frames), null, dir.resolve("kill-2.log")));
                    restarted = true;
                }
            }
        }
        assertThat(back).as("a frame after the restart; failures: " + failures).isNotNull();
        assertThat(back.seq()).isGreaterThan(last);
        assertThat(failures).isNotEmpty().allMatch(e -> e.getMessage().contains("rtsp rtsp://127.0.0.1:" + port));
    }

    @Test
    void aWrongPasswordIsOneClearErrorAndTheRightOneStreams() throws Exception {
        GstTesting.requireGstreamer("rtspsrc", "openh264enc", "avdec_h264", "pngdec", "multifilesrc");
        RtspTestServer srv = server(h264(frames), new String[] {"operator", "s3cret"});
        GstFrameSource bad = source(GstFrameSource.rtsp(srv.uri(), new CameraCredentials("operator", "wrong"), GstFrameSource.Transport.TCP));
        assertThatThrownBy(bad::grab).isInstanceOfSatisfying(FrameSourceException.class,
                        e -> assertThat(e.kind()).isEqualTo(FrameSourceException.Kind.UNAVAILABLE))
                .hasMessageContaining("wrong user name or password").hasMessageContaining("operator").hasMessageNotContaining("wrong\"");
        GstFrameSource none = source(GstFrameSource.rtsp(srv.uri(), null, GstFrameSource.Transport.TCP));
        assertThatThrownBy(none::grab).hasMessageContaining(CameraCredentials.ENV_USER);
        URI withInfo = URI.create("rtsp://operator:s3cret@127.0.0.1:" + srv.port + "/live");
        GstFrameSource good = source(GstFrameSource.rtsp(withInfo, CameraCredentials.fromUserInfo(withInfo), GstFrameSource.Transport.TCP));
        assertThat(good.describe()).doesNotContain("s3cret");
        assertThat(good.grab().image().width).isEqualTo(320);
    }

    @Test
    void aPipelineGetsTheStationsSinkAndAMissingElementNamesThePackages() throws Exception {
        GstTesting.requireGstreamer("multifilesrc", "pngdec", "videoconvert", "appsink");
        GstFrameSource p = source(GstFrameSource.pipeline("multifilesrc location=" + frames.resolve("f%03d.png")
                + " loop=true caps=image/png,framerate=20/1 ! pngdec"));
        assertThat(p.launchLine()).endsWith("! videoconvert ! appsink name=pose");
        long last = 0;
        for (int i = 0; i < 4; i++) {
            Frame f = p.grab();
            assertThat(f.image().width).isEqualTo(320);
            assertThat(f.seq()).isGreaterThan(last);
            last = f.seq();
        }
        GstFrameSource own = source(GstFrameSource.pipeline("videotestsrc is-live=true ! video/x-raw,width=161,height=99 ! videoconvert ! appsink name=pose"));
        assertThat(own.launchLine()).doesNotContain("appsink name=pose !");
        Frame odd = own.grab(); // 161 * 3 = 483 bytes a row, padded to 484 by GStreamer
        assertThat(odd.image().width).isEqualTo(161);
        assertThat(odd.image().stride).isEqualTo(484);
        GstFrameSource missing = source(GstFrameSource.pipeline("nosuchcamerasrc ! videoconvert"));
        assertThatThrownBy(missing::grab).isInstanceOfSatisfying(FrameSourceException.class,
                        e -> assertThat(e.kind()).isEqualTo(FrameSourceException.Kind.UNAVAILABLE))
                .hasMessageContaining("nosuchcamerasrc").hasMessageContaining(GstRuntime.DEBIAN_PACKAGES);
    }

    @Test
    void closeUnblocksAGrab() throws Exception {
        GstTesting.requireGstreamer("rtspsrc");
        // A TCP listener that accepts and never answers: rtspsrc waits for its RTSP reply.
        try (java.net.ServerSocket silent = new java.net.ServerSocket(0, 5, java.net.InetAddress.getLoopbackAddress())) {
            GstFrameSource s = source(GstFrameSource.rtsp(URI.create("rtsp://127.0.0.1:" + silent.getLocalPort() + "/x"), null,
                    GstFrameSource.Transport.TCP, 100, Duration.ofSeconds(60), Duration.ofSeconds(60), Duration.ofMillis(100), Duration.ofSeconds(1)));
            Thread t = new Thread(() -> {
                try {
                    Thread.sleep(300);
                } catch (InterruptedException ignored) {
                    // test ends
                }
                s.close();
            });
            t.start();
            long t0 = System.nanoTime();
            assertThatThrownBy(s::grab).isInstanceOfSatisfying(FrameSourceException.class,
                    e -> assertThat(e.kind()).isEqualTo(FrameSourceException.Kind.CLOSED));
            assertThat((System.nanoTime() - t0) / 1e9).isLessThan(30);
            t.join();
        }
    }
}

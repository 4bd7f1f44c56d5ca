package org.autoid.pose.station;

import com.sun.net.httpserver.BasicAuthenticator;
import com.sun.net.httpserver.HttpServer;
import org.autoid.pose.adapter.camera.CameraCredentials;
import org.autoid.pose.adapter.camera.FrameSource;
import org.autoid.pose.adapter.camera.GstFrameSource;
import org.autoid.pose.adapter.camera.GstTesting;
import org.autoid.pose.adapter.camera.MjpegFrameSource;
import org.autoid.pose.adapter.camera.RtspTestServer;
import org.autoid.pose.adapter.image.ImageFiles;
import org.autoid.pose.adapter.reader.BriReaderConfig;
import org.autoid.pose.adapter.reader.sim.BriSimulator;
import org.autoid.pose.adapter.reader.sim.SimTag;
import org.autoid.pose.core.geometry.Pose;
import org.autoid.pose.core.geometry.Side;
import org.autoid.pose.core.sim.GroundTruth;
import org.autoid.pose.core.sim.RenderedScene;
import org.autoid.pose.core.sim.SceneRenderer;
import org.autoid.pose.core.sim.SceneSpec;
import org.autoid.pose.testing.Tools;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.net.URI;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicInteger;

import static org.assertj.core.api.Assertions.assertThat;
import static org.autoid.pose.station.StationEndToEndTest.assertNoFrameLostOrDuplicated;
import static org.autoid.pose.station.StationSimTest.await;

/**
 * IP cameras as sold today, played by real streamers on loopback, through the whole station: ffmpeg's
 * MJPEG server (both the Content-Type it sends by default and the right one), an RTSP/H.264 stream of
 * rendered frames read through GStreamer (poses within the renderer's truth), the RTSP server killed and
 * restarted, and a wrong password (one clear error, no retry storm).
 */
class StationIpCameraTest {
    @TempDir
    static Path dir;
    static final SceneSpec SCENE = SimulatedStation.scene(320, 240, 1).toBuilder().resting(Side.TOP, 0.06, 0.01, 140).build();
    static RenderedScene scene;
    static Path png;

    @BeforeAll
    static void render() throws Exception {
        scene = SceneRenderer.render(SCENE);
        png = dir.resolve("f000.png");
        ImageFiles.write(scene.image(), png);
    }

    private static void assertNearTruth(PoseEvent p, GroundTruth gt) {
        Pose pose = p.result().pose().estimate().pose();
        assertThat(pose.sideUp().number).isEqualTo(gt.sideUp());
        assertThat(pose.centre().minus(gt.pose().centre()).norm()).isLessThan(0.001);
        assertThat(Math.abs(Pose.normalizeDeg(pose.yawDeg() - gt.pose().yawDeg() + 180) - 180)).isLessThan(0.5);
    }

    private static BriSimulator tagAlwaysThere() {
        BriSimulator bs = new BriSimulator();
        bs.setTags(List.of(SimTag.of(SimulatedStation.SAMPLE_EPC_HEX, 1)));
        return bs;
    }

    private static long poses(List<StationEvent> ev) {
        return ev.stream().filter(e -> e instanceof PoseEvent).count();
    }

    /** Runs the station on {@code src} until {@code n} poses; returns the events. */
    private static List<StationEvent> poseFrames(FrameSource src, int n) throws Exception {
        List<StationEvent> events = new CopyOnWriteArrayList<>();
        try (BriSimulator bs = tagAlwaysThere()) {
            Station st = new Station(StationConfig.builder(src, bs.newInProcessReader(BriReaderConfig.defaults()), SCENE.camera())
                    .pollPeriod(Duration.ofMillis(50)).build());
            st.addListener(events::add);
            st.start();
            try {
                await(events, ev -> poses(ev) >= n, Duration.ofSeconds(90));
            } finally {
                st.stop();
            }
            assertNoFrameLostOrDuplicated(events, st);
        }
        for (StationEvent e : events) if (e instanceof PoseEvent p) assertNearTruth(p, scene.truth());
        return events;
    }

    @Test
    void ffmpegsMjpegServerWithItsDefaultAndTheRightContentType() throws Exception {
        Path ffmpeg = Tools.requireTool("ffmpeg");
        for (String contentType : new String[] {null, "multipart/x-mixed-replace;boundary=ffmpeg"}) {
            int port = Tools.freeTcpPort();
            List<String> cmd = new ArrayList<>(List.of(ffmpeg.toString(), "-hide_banner", "-loglevel", "error", "-re", "-loop", "1",
                    "-framerate", "10", "-i", png.toString(), "-q:v", "2", "-f", "mpjpeg"));
            if (contentType != null) cmd.addAll(List.of("-content_type", contentType));
            cmd.addAll(List.of("-listen", "1", "http://127.0.0.1:" + port + "/stream"));
            Process p = new ProcessBuilder(cmd).redirectErrorStream(true).redirectOutput(dir.resolve("ffmpeg-" + port + ".log").toFile()).start();
            try {
                // ffmpeg takes a moment to listen: the source's own reconnect covers it (LOST, then STREAMING).
                MjpegFrameSource src = new MjpegFrameSource(URI.create("http://127.0.0.1:" + port + "/stream"), null, null,
                        Duration.ofSeconds(3), Duration.ofSeconds(5), Duration.ofMillis(50), Duration.ofMillis(500));
                List<StationEvent> ev = poseFrames(src, 8);
                assertThat(ev).as("content type " + contentType).noneMatch(e -> e instanceof CameraEvent c
                        && c.message().contains("not an MJPEG stream"));
            } finally {
                p.destroyForcibly();
                p.waitFor(30, TimeUnit.SECONDS);
            }
        }
    }

    @Test
    void rtspH264OfRenderedFramesThroughGstreamerGivesTheRenderersPoses() throws Exception {
        GstTesting.requireGstreamer("rtspsrc", "openh264enc", "avdec_h264", "pngdec", "multifilesrc");
        try (RtspTestServer srv = RtspTestServer.start(Tools.freeTcpPort(), "/live", h264(), null, dir.resolve("rtsp.log"))) {
            List<StationEvent> ev = poseFrames(GstFrameSource.rtsp(srv.uri(), null, GstFrameSource.Transport.TCP), 10);
            List<PoseEvent> ps = ev.stream().filter(e -> e instanceof PoseEvent).map(e -> (PoseEvent) e).toList();
            assertThat(ps).allMatch(p -> p.frame().timings().latencyMs() >= 0);
        }
    }

    private static String h264() {
        return "( multifilesrc location=" + dir.resolve("f%03d.png") + " loop=true caps=image/png,framerate=10/1 ! pngdec ! videoconvert"
                + " ! video/x-raw,format=I420 ! openh264enc bitrate=4000000 ! h264parse ! rtph264pay name=pay0 pt=96 config-interval=1 )";
    }

    @Test
    void theRtspServerKilledAndRestartedTheStationReconnects() throws Exception {
        GstTesting.requireGstreamer("rtspsrc", "openh264enc", "avdec_h264", "pngdec", "multifilesrc");
        int port = Tools.freeTcpPort();
        List<StationEvent> events = new CopyOnWriteArrayList<>();
        RtspTestServer srv = RtspTestServer.start(port, "/live", h264(), null, dir.resolve("kill-1.log"));
        RtspTestServer again = null;
        try (BriSimulator bs = tagAlwaysThere()) {
            GstFrameSource src = GstFrameSource.rtsp(srv.uri(), null, GstFrameSource.Transport.TCP, 100,
                    Duration.ofSeconds(10), Duration.ofSeconds(2), Duration.ofMillis(100), Duration.ofMillis(800));
            Station st = new Station(StationConfig.builder(src, bs.newInProcessReader(BriReaderConfig.defaults()), SCENE.camera())
                    .pollPeriod(Duration.ofMillis(50)).build());
            st.addListener(events::add);
            st.start();
            try {
                await(events, ev -> poses(ev) >= 3, Duration.ofSeconds(60));
                srv.kill();
                await(events, ev -> ev.stream().anyMatch(e -> e instanceof CameraEvent c && c.state() == CameraEvent.State.LOST),
                        Duration.ofSeconds(30));
                again = RtspTestServer.start(port, "/live", h264(), null, dir.resolve("kill-2.log"));
                int lostAt = events.size();
                await(events, ev -> poses(ev.subList(lostAt, ev.size())) >= 3, Duration.ofSeconds(60));
            } finally {
                st.stop();
            }
            int lost = events.indexOf(events.stream().filter(e -> e instanceof CameraEvent c && c.state() == CameraEvent.State.LOST)
                    .findFirst().orElseThrow());
            assertThat(events.subList(lost, events.size())).anyMatch(e -> e instanceof CameraEvent c && c.state() == CameraEvent.State.STREAMING);
            assertThat(events).noneMatch(e -> e instanceof CameraEvent c && c.state() == CameraEvent.State.ENDED
                    && events.indexOf(e) < events.size() - 1); // the loss never ended the source
            for (StationEvent e : events) if (e instanceof PoseEvent p) assertNearTruth(p, scene.truth());
            assertNoFrameLostOrDuplicated(events, st);
        } finally {
            srv.kill();
            if (again != null) again.kill();
        }
    }

    @Test
    void aWrongPasswordIsOneEndedEventAndNoRetryStorm() throws Exception {
        AtomicInteger requests = new AtomicInteger();
        HttpServer http = HttpServer.create(new InetSocketAddress(InetAddress.getLoopbackAddress(), 0), 0);
        var ctx = http.createContext("/video", x -> {
            x.sendResponseHeaders(500, -1); // never reached: the authenticator refuses first
            x.close();
        });
        ctx.getFilters().add(com.sun.net.httpserver.Filter.beforeHandler("count", x -> requests.incrementAndGet()));
        ctx.setAuthenticator(new BasicAuthenticator("camera") {
            @Override
            public boolean checkCredentials(String u, String p) {
                return false;
            }
        });
        http.start();
        List<StationEvent> events = new CopyOnWriteArrayList<>();
        try (BriSimulator bs = tagAlwaysThere()) {
            MjpegFrameSource src = new MjpegFrameSource(URI.create("http://127.0.0.1:" + http.getAddress().getPort() + "/video"),
                    new CameraCredentials("operator", "wrong-one"), null, Duration.ofSeconds(3), Duration.ofSeconds(3),
                    Duration.ofMillis(10), Duration.ofMillis(50));
            Station st = new Station(StationConfig.builder(src, bs.newInProcessReader(BriReaderConfig.defaults()), SCENE.camera())
                    .pollPeriod(Duration.ofMillis(50)).build());
            st.addListener(events::add);
            st.start();
            try {
                assertThat(st.awaitSourceEnd(30, TimeUnit.SECONDS)).isTrue();
            } finally {
                st.stop();
            }
        } finally {
            http.stop(0);
        }
        List<CameraEvent> cams = events.stream().filter(e -> e instanceof CameraEvent).map(e -> (CameraEvent) e).toList();
        assertThat(cams).hasSize(1);
        assertThat(cams.get(0).state()).isEqualTo(CameraEvent.State.ENDED);
        assertThat(cams.get(0).message()).contains("wrong user name or password").doesNotContain("wrong-one");
        assertThat(requests.get()).isEqualTo(2); // the challenge and the one answer
    }
}

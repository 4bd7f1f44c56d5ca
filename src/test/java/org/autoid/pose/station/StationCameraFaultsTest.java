package org.autoid.pose.station;

import org.autoid.pose.adapter.camera.FolderFrameSource;
import org.autoid.pose.adapter.camera.MjpegFrameSource;
import org.autoid.pose.adapter.camera.MjpegTestServer;
import org.autoid.pose.adapter.image.ImageFiles;
import org.autoid.pose.adapter.image.Jpeg;
import org.autoid.pose.adapter.reader.BriReaderConfig;
import org.autoid.pose.adapter.reader.sim.BriSimulator;
import org.autoid.pose.adapter.reader.sim.SimTag;
import org.autoid.pose.core.geometry.Pose;
import org.autoid.pose.core.geometry.Side;
import org.autoid.pose.core.sim.GroundTruth;
import org.autoid.pose.core.sim.RenderedScene;
import org.autoid.pose.core.sim.SceneRenderer;
import org.autoid.pose.core.sim.SceneSpec;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.List;
import java.util.Set;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.TimeUnit;

import static org.assertj.core.api.Assertions.assertThat;
import static org.autoid.pose.station.StationEndToEndTest.assertNoFrameLostOrDuplicated;
import static org.autoid.pose.station.StationSimTest.await;

/** Camera faults seen by the whole station: a cut MJPEG stream, a corrupt JPEG part, a corrupt file in a folder. */
class StationCameraFaultsTest {
    @TempDir
    Path dir;

    static final SceneSpec SCENE = SimulatedStation.scene(320, 240, 1).toBuilder().resting(Side.TOP, 0.06, 0.01, 140).build();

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

    @Test
    void aCutStreamAndACorruptPartAreReportedAndTheStationRecovers() throws Exception {
        RenderedScene r = SceneRenderer.render(SCENE);
        List<StationEvent> events = new CopyOnWriteArrayList<>();
        try (MjpegTestServer server = new MjpegTestServer(List.of(Jpeg.encode(r.image(), 95)), 20);
             BriSimulator bs = tagAlwaysThere()) {
            server.queue(new MjpegTestServer.Plan(40, Set.of(25), true)); // corrupt part 25, cut after 40
            MjpegFrameSource src = new MjpegFrameSource(server.uri(), Duration.ofSeconds(2), Duration.ofSeconds(2),
                    Duration.ofMillis(30), Duration.ofMillis(200));
            Station st = new Station(StationConfig.builder(src, bs.newInProcessReader(BriReaderConfig.defaults()), SCENE.camera())
                    .pollPeriod(Duration.ofMillis(50)).build());
            st.addListener(events::add);
            st.start();
            try {
                await(events, ev -> ev.stream().anyMatch(e -> e instanceof CameraEvent c && c.state() == CameraEvent.State.FRAME_ERROR),
                        Duration.ofSeconds(15));
                await(events, ev -> ev.stream().anyMatch(e -> e instanceof CameraEvent c && c.state() == CameraEvent.State.LOST),
                        Duration.ofSeconds(15));
                int lost = events.size();
                await(events, ev -> ev.subList(lost, ev.size()).stream().filter(e -> e instanceof PoseEvent).count() >= 3,
                        Duration.ofSeconds(15));
            } finally {
                st.stop();
            }
            assertThat(server.connections()).isGreaterThanOrEqualTo(2);
            CameraEvent bad = events.stream().filter(e -> e instanceof CameraEvent c && c.state() == CameraEvent.State.FRAME_ERROR)
                    .map(e -> (CameraEvent) e).findFirst().orElseThrow();
            assertThat(bad.message()).contains("not a JPEG");
            // STREAMING again after the loss.
            int lostAt = events.indexOf(events.stream().filter(e -> e instanceof CameraEvent c && c.state() == CameraEvent.State.LOST).findFirst().orElseThrow());
            assertThat(events.subList(lostAt, events.size())).anyMatch(e -> e instanceof CameraEvent c && c.state() == CameraEvent.State.STREAMING);
            for (StationEvent e : events) if (e instanceof PoseEvent p) assertNearTruth(p, r.truth());
            assertNoFrameLostOrDuplicated(events, st);
        }
    }

    @Test
    void aFolderWithACorruptFilePlayedOnce() throws Exception {
        RenderedScene r = SceneRenderer.render(SCENE);
        for (int i = 0; i < 5; i++) ImageFiles.write(r.image(), dir.resolve("f" + i + ".png"));
        Files.write(dir.resolve("f2b.png"), new byte[] {1, 2, 3, 4});
        List<StationEvent> events = new CopyOnWriteArrayList<>();
        try (BriSimulator bs = tagAlwaysThere()) {
            FolderFrameSource src = FolderFrameSource.of(dir, 20, false);
            Station st = new Station(StationConfig.builder(src, bs.newInProcessReader(BriReaderConfig.defaults()), SCENE.camera())
                    .pollPeriod(Duration.ofMillis(30)).build());
            st.addListener(events::add);
            // The lookup must be done before frames count: wait for it with frames flowing, then replay.
            st.start();
            assertThat(st.awaitSourceEnd(10, TimeUnit.SECONDS)).isTrue();
            st.stop();
            assertThat(events).anyMatch(e -> e instanceof CameraEvent c && c.state() == CameraEvent.State.FRAME_ERROR
                    && c.message().contains("f2b.png"));
            assertThat(events).anyMatch(e -> e instanceof CameraEvent c && c.state() == CameraEvent.State.ENDED);
            List<FrameEvent> frames = events.stream().filter(e -> e instanceof FrameEvent).map(e -> (FrameEvent) e).toList();
            assertThat(frames.size() + st.stats().dropped()).isEqualTo(5);
            assertThat(frames.stream().map(f -> f.frame().seq())).doesNotContain(4L); // seq 4 was the corrupt file (f2b sorts after f2)
            for (StationEvent e : events) if (e instanceof PoseEvent p) assertNearTruth(p, r.truth());
            assertNoFrameLostOrDuplicated(events, st);
        }
    }

    @Test
    void aFrameOfTheWrongSizeIsAnErrorNotAPose() throws Exception {
        RenderedScene r = SceneRenderer.render(SCENE.toBuilder().camera(SCENE.camera().withSize(160, 120)).build());
        List<StationEvent> events = new CopyOnWriteArrayList<>();
        try (BriSimulator bs = tagAlwaysThere()) {
            Station st = new Station(StationConfig.builder(FolderFrameSource.ofImages(List.of(r.image()), 30, true),
                    bs.newInProcessReader(BriReaderConfig.defaults()), SCENE.camera()).pollPeriod(Duration.ofMillis(30)).build());
            st.addListener(events::add);
            st.start();
            try {
                await(events, ev -> ev.stream().anyMatch(e -> e instanceof FrameErrorEvent), Duration.ofSeconds(10));
            } finally {
                st.stop();
            }
            FrameErrorEvent e = events.stream().filter(x -> x instanceof FrameErrorEvent).map(x -> (FrameErrorEvent) x).findFirst().orElseThrow();
            assertThat(e.result().message()).contains("160x120").contains("320x240");
            assertThat(events).noneMatch(x -> x instanceof PoseEvent);
        }
    }
}

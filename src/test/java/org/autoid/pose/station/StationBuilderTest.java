package org.autoid.pose.station;

import org.autoid.pose.adapter.camera.FolderFrameSource;
import org.autoid.pose.adapter.camera.Frame;
import org.autoid.pose.adapter.camera.FrameSource;
import org.autoid.pose.adapter.camera.FrameSourceException;
import org.autoid.pose.adapter.camera.SimulatedCamera.Placement;
import org.autoid.pose.adapter.reader.ConnectionState;
import org.autoid.pose.adapter.reader.TagReader;
import org.autoid.pose.core.geometry.Side;
import org.autoid.pose.core.sim.SceneRenderer;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.concurrent.atomic.AtomicReference;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

/** The one way to assemble a station: typed choices in, a station and everything it owns out, closed together. */
class StationBuilderTest {
    @TempDir Path dir;

    /** A source of one rendered frame that remembers being closed. */
    static final class RecordingSource implements FrameSource {
        final FrameSource inner = FolderFrameSource.ofImages(
                List.of(SceneRenderer.render(SimulatedStation.scene(160, 120, 0)).image()), 10, true);
        final AtomicBoolean closed = new AtomicBoolean();

        @Override public String describe() { return "recording " + inner.describe(); }
        @Override public Frame grab() throws FrameSourceException, InterruptedException { return inner.grab(); }
        @Override public void close() { closed.set(true); inner.close(); }
    }

    /** The simulated reader, remembering the reader it made. */
    static final class RecordingReader implements ReaderChoice {
        final AtomicReference<TagReader> made = new AtomicReference<>();

        @Override public TagReader open(Owned owned) {
            TagReader r = ReaderChoice.simulator().open(owned);
            made.set(r);
            return r;
        }

        @Override public String describe() { return "recording simulator"; }
    }

    @Test
    void theSimulatedRigAndTheSimulatedReaderShareOneSceneAndAPoseComesOut() throws Exception {
        CameraChoice.SimulatedRig rig = CameraChoice.simulatedRig(320, 240, 30)
                .placed(AntennaField.DEFAULT, Placement.at(Side.TOP, AntennaField.DEFAULT.x(), AntennaField.DEFAULT.y(), 25));
        List<StationEvent> events = new CopyOnWriteArrayList<>();
        TagReader reader;
        try (BuiltStation built = new StationBuilder(rig).reader(ReaderChoice.simulator())
                .settings(b -> b.pollPeriod(Duration.ofMillis(50))).build()) {
            assertThat(built.simulated()).isPresent();
            assertThat(built.config().camera()).isEqualTo(built.simulated().get().cameraParams());
            assertThat(built.config().pollPeriod()).isEqualTo(Duration.ofMillis(50));
            reader = built.config().reader();
            built.station().addListener(events::add);
            built.station().start();
            StationSimTest.await(events, ev -> ev.stream().anyMatch(e -> e instanceof PoseEvent), Duration.ofSeconds(20));
            PoseEvent p = (PoseEvent) events.stream().filter(e -> e instanceof PoseEvent).findFirst().orElseThrow();
            assertThat(p.result().epcText()).isEqualTo("urn:epc:id:gid:95100000.12345.1");
            StationSimTest.assertMatchesTruth(p, built.simulated().get().camera().truthOf(p.frame().seq()));
            // the box leaves the field: the rig's simulated reader no longer reads its tag
            built.simulated().get().place(Placement.none());
            StationSimTest.await(events, ev -> ev.stream().anyMatch(e -> e instanceof TagDepartedEvent), Duration.ofSeconds(20));
        }
        assertThat(reader.status().state()).isEqualTo(ConnectionState.CLOSED);
    }

    @Test
    void closingAStationThatNeverStartedClosesItsSourceAndReader() throws Exception {
        RecordingSource src = new RecordingSource();
        RecordingReader reader = new RecordingReader();
        BuiltStation built = new StationBuilder(owned -> src).cameraParams(SimulatedStation.scene(160, 120, 0).camera())
                .reader(reader).build();
        assertThat(built.simulated()).isEmpty();
        assertThat(src.closed).isFalse();
        built.close();
        assertThat(src.closed).isTrue();
        assertThat(reader.made.get().status().state()).isEqualTo(ConnectionState.CLOSED);
        built.close(); // idempotent
    }

    @Test
    void aFailedBuildClosesWhatItHadOpenedAndNamesTheBadChoice() {
        RecordingSource src = new RecordingSource();
        StationBuilder badReader = new StationBuilder(owned -> src).cameraParams(SimulatedStation.scene(160, 120, 0).camera())
                .reader(ReaderChoice.tcp("127.0.0.1:99999"));
        assertThatThrownBy(badReader::build).isInstanceOf(IllegalArgumentException.class).hasMessageContaining("127.0.0.1:99999")
                .hasMessageContaining("port must be 1..65535");
        assertThat(src.closed).isTrue();

        RecordingSource src2 = new RecordingSource();
        RecordingReader reader = new RecordingReader();
        Path missing = dir.resolve("no-table.txt");
        StationBuilder badOns = new StationBuilder(owned -> src2).cameraParams(SimulatedStation.scene(160, 120, 0).camera())
                .reader(reader).ons(OnsChoice.table(missing));
        assertThatThrownBy(badOns::build).isInstanceOf(UncheckedIOException.class).hasMessageContaining(missing.toString());
        assertThat(src2.closed).isTrue();
        assertThat(reader.made.get().status().state()).isEqualTo(ConnectionState.CLOSED);
    }

    @Test
    void aFolderThatIsNotThereIsAnIOExceptionAndARealCameraNeedsItsParameters() {
        assertThatThrownBy(() -> new StationBuilder(new CameraChoice.Folder(dir.resolve("nothing"), 5, true))
                .cameraParams(SimulatedStation.scene(160, 120, 0).camera()).build())
                .isInstanceOf(IOException.class).hasMessageContaining("nothing");
        RecordingSource src = new RecordingSource();
        assertThatThrownBy(() -> new StationBuilder(owned -> src).build()).isInstanceOf(IllegalStateException.class)
                .hasMessageContaining("camera parameters");
        assertThat(src.closed).isFalse(); // never opened
    }

    @Test
    void theOnsChoicesDefaultToTheOnsAdaptersRootAndTimeout() {
        OnsChoice.DnsServer d = (OnsChoice.DnsServer) OnsChoice.dns("127.0.0.1:5353");
        assertThat(d.root()).isEqualTo(org.autoid.pose.core.autoid.OnsName.DEFAULT_ROOT);
        assertThat(d.timeout()).isEqualTo(org.autoid.pose.adapter.ons.OnsResolver.DEFAULT_TIMEOUT);
        assertThatThrownBy(() -> new OnsChoice.DnsServer("127.0.0.1", "onsepc.com", Duration.ZERO))
                .isInstanceOf(IllegalArgumentException.class).hasMessageContaining("timeout");
        assertThatThrownBy(() -> OnsChoice.dns(" ").open()).hasMessageContaining("host:port");
    }

    @Test
    void ownedClosesNewestFirstAndKeepsGoingPastAFailure() {
        List<String> closed = new ArrayList<>();
        Owned o = new Owned();
        o.add(() -> closed.add("first"));
        o.add(() -> { closed.add("failing"); throw new IllegalStateException("boom"); });
        o.add(() -> closed.add("last"));
        o.close();
        o.close();
        assertThat(closed).containsExactly("last", "failing", "first");
    }
}

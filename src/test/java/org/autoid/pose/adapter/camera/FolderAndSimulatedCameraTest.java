package org.autoid.pose.adapter.camera;

import org.autoid.pose.adapter.camera.SimulatedCamera.Placement;
import org.autoid.pose.adapter.image.ImageFiles;
import org.autoid.pose.core.geometry.Side;
import org.autoid.pose.core.sim.SceneSpec;
import org.autoid.pose.core.sim.SceneSuites;
import org.autoid.pose.core.vision.image.RgbU8;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CountDownLatch;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

class FolderAndSimulatedCameraTest {
    @TempDir
    Path dir;

    @Test
    void aFolderLoopsInNameOrderAtItsRate() throws Exception {
        for (int i = 0; i < 3; i++) ImageFiles.write(new RgbU8(8 + i, 8), dir.resolve("f" + i + ".png"));
        Files.writeString(dir.resolve("notes.txt"), "ignored");
        try (FolderFrameSource src = FolderFrameSource.of(dir, 50, true)) {
            long t0 = System.nanoTime();
            List<Integer> widths = new ArrayList<>();
            long last = 0;
            for (int i = 0; i < 7; i++) {
                Frame f = src.grab();
                widths.add(f.image().width);
                assertThat(f.seq()).isGreaterThan(last);
                last = f.seq();
            }
            assertThat(widths).containsExactly(8, 9, 10, 8, 9, 10, 8);
            assertThat((System.nanoTime() - t0) / 1e6).as("7 frames at 50 fps take about 120 ms").isBetween(100.0, 2000.0);
        }
    }

    @Test
    void onceEndsWithClosedAndAnEmptyFolderIsAnError() throws Exception {
        ImageFiles.write(new RgbU8(8, 8), dir.resolve("a.png"));
        FolderFrameSource src = FolderFrameSource.of(dir, 0, false);
        src.grab();
        assertThatThrownBy(src::grab).isInstanceOfSatisfying(FrameSourceException.class,
                e -> assertThat(e.kind()).isEqualTo(FrameSourceException.Kind.CLOSED));
        Path empty = Files.createDirectory(dir.resolve("empty"));
        assertThatThrownBy(() -> FolderFrameSource.of(empty, 1, true)).hasMessageContaining("no PNG");
    }

    @Test
    void theSimulatedCameraRendersWhereTheBoxIsAndKeepsTheTruth() throws Exception {
        SceneSpec base = SceneSpec.builder().box(SceneSuites.paperBox()).build();
        try (SimulatedCamera cam = new SimulatedCamera(base, 0, Placement.at(Side.TOP, 0.05, 0, 10))) {
            List<Placement> seen = new ArrayList<>();
            cam.addPlacementListener(seen::add);
            Frame a = cam.grab();
            Frame b = cam.grab();
            assertThat(b.image()).as("a still scene without noise is reused").isSameAs(a.image());
            assertThat(cam.truthOf(a.seq()).pose().centre().x()).isEqualTo(0.05, org.assertj.core.data.Offset.offset(1e-9));
            // Set from another thread while the camera runs.
            CountDownLatch set = new CountDownLatch(1);
            new Thread(() -> {
                cam.setPlacement(Placement.at(Side.RIGHT, 0.02, 0.01, 200));
                set.countDown();
            }).start();
            set.await();
            Frame c = cam.grab();
            assertThat(c.image()).isNotSameAs(a.image());
            assertThat(cam.truthOf(c.seq()).sideUp()).isEqualTo(6);
            cam.setAnimation(t -> Placement.none());
            Frame d = cam.grab();
            assertThat(cam.truthOf(d.seq())).isNull();
            assertThat(seen).contains(Placement.none());
        }
    }
}

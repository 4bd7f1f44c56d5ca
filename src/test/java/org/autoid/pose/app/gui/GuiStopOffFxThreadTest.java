package org.autoid.pose.app.gui;

import javafx.application.Platform;
import javafx.stage.Stage;
import org.autoid.pose.adapter.camera.Frame;
import org.autoid.pose.adapter.camera.FrameSource;
import org.autoid.pose.adapter.camera.FrameSourceException;
import org.autoid.pose.app.gui.feed.Feed;
import org.autoid.pose.app.gui.feed.SimulatedFeed;
import org.autoid.pose.core.geometry.CameraParams;
import org.autoid.pose.station.SimulatedStation;
import org.autoid.pose.station.Station;
import org.autoid.pose.station.StationConfig;
import org.junit.jupiter.api.Test;
import org.testfx.framework.junit5.Start;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;

import static org.assertj.core.api.Assertions.assertThat;

/**
 * Switching the source while the running station is slow to stop: the station's camera takes
 * until the test releases it to close (a device slow to let go). The FX thread keeps answering
 * meanwhile, the view says "stopping…", and the next source starts once the old one has stopped.
 */
class GuiStopOffFxThreadTest extends GuiTestSupport {
    @Start void start(Stage s) { open(s); }

    /** The simulated rig's camera, whose close() waits until {@link #release} (at most a minute). */
    static final class SlowToClose implements FrameSource {
        final FrameSource camera;
        final CountDownLatch closing = new CountDownLatch(1), release = new CountDownLatch(1), closed = new CountDownLatch(1);

        SlowToClose(FrameSource camera) { this.camera = camera; }

        @Override public Frame grab() throws InterruptedException, FrameSourceException { return camera.grab(); }
        @Override public String describe() { return "slow-to-close camera"; }

        @Override
        public void close() {
            closing.countDown();
            try {
                release.await(60, TimeUnit.SECONDS);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            }
            camera.close();
            closed.countDown();
        }
    }

    /** The window's view of a running station, reduced to what this test needs: start it, stop it. */
    record StationOnly(Station station, AutoCloseable owned) implements Feed {
        @Override public void start() { station.start(); }
        @Override public void setCamera(CameraParams camera) { }

        @Override
        public void close() {
            station.stop();
            try { owned.close(); } catch (Exception ignored) { }
        }
    }

    @Test
    void switchingWhileTheStationStopsKeepsTheWindowAnsweringAndSaysStopping() throws Exception {
        SimulatedStation ss = SimulatedStation.paperRig(320, 240, 8);
        SlowToClose cam = new SlowToClose(ss.camera());
        try {
            Station station = new Station(StationConfig.builder(cam, ss.newInProcessReader(), ss.cameraParams()).build());
            fxRun(() -> window.context().useFeed(new StationOnly(station, ss), false));
            waitUntil("the slow station processing frames", 20, () -> station.stats().processed() > 0);

            // The operator picks the renderer: the call returns while the station is still stopping.
            fxRun(() -> window.context().useRendererOnly());
            assertThat(cam.closing.await(20, TimeUnit.SECONDS)).as("the station began to stop").isTrue();
            assertThat(fx(() -> window.context().feed())).isInstanceOf(SimulatedFeed.class);
            List<Long> answers = new ArrayList<>();
            for (int i = 0; i < 3; i++) { // the FX thread runs other work while the stop is in progress
                CountDownLatch ran = new CountDownLatch(1);
                Platform.runLater(ran::countDown);
                assertThat(ran.await(10, TimeUnit.SECONDS)).as("FX thread answers during the stop").isTrue();
                answers.add(cam.closed.getCount());
            }
            assertThat(answers).as("all while the camera was still closing").containsOnly(1L);
            // the camera state the status bar and the devices panel show
            waitUntil("the camera state says stopping…", 10, () -> window.context().model().cameraStateProperty().get().contains("stopping…"));
            assertThat(cam.closed.getCount()).isEqualTo(1);

            cam.release.countDown();
            assertThat(cam.closed.await(20, TimeUnit.SECONDS)).as("the station finished stopping").isTrue();
            // then the renderer starts: its frames replace the station's
            waitForFrame("a frame from the renderer", 20, f -> f.source().equals("simulator") && f.truth() != null);
            waitUntil("the stopping note gone", 10, () -> !window.context().model().cameraStateProperty().get().contains("stopping"));
        } finally {
            cam.release.countDown();
        }
    }
}

package org.autoid.pose.app.gui;

import javafx.geometry.Point2D;
import javafx.scene.input.MouseButton;
import org.autoid.pose.adapter.image.ImageFiles;
import org.autoid.pose.app.gui.feed.SimulatedFeed.BoxPlacement;
import org.autoid.pose.app.gui.model.FrameResult;
import org.autoid.pose.app.gui.view.ImageFit;
import org.autoid.pose.core.geometry.Pose;
import org.autoid.pose.core.geometry.Side;
import org.autoid.pose.core.pose.FrameStatus;
import org.autoid.pose.core.vision.image.RgbU8;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.testfx.api.FxRobot;

import java.nio.file.Path;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

/** The window on the simulator: overlay and pose against the truth, dragging in the table, snapshots, geometry. */
class GuiSimulatorTest extends GuiTestSupport {

    @org.testfx.framework.junit5.Start
    void start(javafx.stage.Stage s) { open(s); }

    @Override protected GuiOptions options() {
        return super.options().withStart(new BoxPlacement(Side.FRONT, 0.06, 0.01, 40));
    }

    @Test
    void overlayShowsTheSideAndThePoseOfTheSimulatorsTruth() {
        FrameResult fr = waitForPose(15);
        var truth = fr.truth();
        Pose p = fr.pose().estimate().pose();
        assertThat(p.sideUp().number).isEqualTo(truth.sideUp()).isEqualTo(3);
        assertThat(p.centre().x()).isCloseTo(truth.pose().centre().x(), within(0.004));
        assertThat(p.centre().y()).isCloseTo(truth.pose().centre().y(), within(0.004));
        assertThat(Math.abs(Pose.normalizeDeg(p.yawDeg() - truth.pose().yawDeg() + 180) - 180)).isLessThan(2.0);
        String label = fx(() -> window.controller().live().poseLabel().getText());
        assertThat(label).startsWith("side 3 up").contains("EPC urn:epc:id:gid:95100000.12345.1");
        assertThat(label).contains(String.format("x %.0f", p.centre().x() * 1000).substring(0, 4));
        // the status bar shows frames/s and the detector's stages
        waitUntil("frames/s", 5, () -> window.context().model().framesPerSecondProperty().get() > 0);
        assertThat(fx(() -> window.controller().status().stagesLabel().getText())).contains("render").contains("label").contains("pose");
    }

    @Test
    void draggingTheBoxInTheTableMovesTheReportedPose(FxRobot robot) {
        FrameResult before = waitForPose(15);
        double x0 = before.pose().estimate().pose().centre().x();
        TablePlanController table = window.controller().table();
        Point2D from = fx(() -> table.canvas().localToScreen(table.toCanvas(0.06, 0.01)));
        Point2D to = fx(() -> table.canvas().localToScreen(table.toCanvas(0.11, 0.01)));
        robot.drag(from, MouseButton.PRIMARY).moveTo(to).drop();
        BoxPlacement moved = fx(() -> window.context().placementProperty().get());
        assertThat(moved.x()).isCloseTo(0.11, within(0.006));
        FrameResult after = waitForFrame("a pose near the new position", 15, f -> f.pose().status() == FrameStatus.OK
                && Math.abs(f.pose().estimate().pose().centre().x() - moved.x()) < 0.004);
        assertThat(after.pose().estimate().pose().centre().x() - x0).isGreaterThan(0.04);
        assertThat(after.pose().estimate().pose().sideUp()).isEqualTo(Side.FRONT);
        // the wheel turns it
        robot.moveTo(to).scroll(2, javafx.geometry.VerticalDirection.UP);
        double yaw = fx(() -> window.context().placementProperty().get().yawDeg());
        assertThat(Math.abs(yaw - 40)).isGreaterThanOrEqualTo(5);
    }

    @Test
    void snapshotOfTheLiveViewHasTheOverlayOnTheMarker(@TempDir Path dir) throws Exception {
        FrameResult fr = waitForPose(15);
        Path png = dir.resolve("overlay.png"), frame = dir.resolve("frame.png"), pose = dir.resolve("pose.json");
        checkOverlayAtMarker(png);
        fxRun(() -> { try { window.controller().saveFrame(frame); window.controller().savePose(pose); } catch (Exception e) { throw new RuntimeException(e); } });
        RgbU8 f = ImageFiles.read(frame);
        assertThat(f.width).isEqualTo(320);
        String json = java.nio.file.Files.readString(pose);
        assertThat(json).contains("\"status\":\"ok\"").contains("\"side_up\":3").contains("\"epc\":\"urn:epc:id:gid:95100000.12345.1\"");
        assertThat(fr.source()).isEqualTo("simulator");
    }

    @Test
    void overlayGeometryMatchesTheImageAtTwoWindowSizes(@TempDir Path dir) throws Exception {
        waitForPose(15);
        for (double[] size : new double[][] {{900, 620}, {1260, 790}}) {
            var surface = window.controller().live().surface();
            double before = fx(surface::getWidth);
            fxRun(() -> { stage.setWidth(size[0]); stage.setHeight(size[1]); });
            // the stage's new width is seen before the layout pass resizes the surface: wait for that pass too
            waitUntil("layout at " + size[0], 5, () -> Math.abs(stage.getWidth() - size[0]) < 1 && Math.abs(surface.getWidth() - before) > 1
                    && Math.abs(surface.imageView().getBoundsInParent().getWidth() - surface.fit().width()) < 0.5
                    && Math.abs(surface.canvas().getWidth() - surface.getWidth()) < 0.5
                    && Math.min(Math.abs(surface.fit().width() - surface.getWidth()), Math.abs(surface.fit().height() - surface.getHeight())) < 0.5);
            // the image view occupies exactly the fitted rectangle, with the image's ratio
            // read together on the FX thread (a layout pass may run between two separate reads)
            Object[] fb = fx(() -> new Object[] {surface.fit(), surface.imageView().getBoundsInParent()});
            ImageFit fit = (ImageFit) fb[0];
            var b = (javafx.geometry.Bounds) fb[1];
            assertThat(b.getMinX()).isCloseTo(fit.offsetX(), within(0.5));
            assertThat(b.getMinY()).isCloseTo(fit.offsetY(), within(0.5));
            assertThat(b.getWidth()).isCloseTo(fit.width(), within(0.5));
            assertThat(b.getHeight()).isCloseTo(fit.height(), within(0.5));
            assertThat(fit.width() / fit.height()).isCloseTo(320.0 / 240, within(1e-6));
            double w = fx(surface::getWidth), h = fx(surface::getHeight);
            assertThat(Math.min(Math.abs(fit.width() - w), Math.abs(fit.height() - h))).isLessThan(0.5);
            checkOverlayAtMarker(dir.resolve("overlay-" + (int) size[0] + ".png"));
        }
    }

    /** Saves the live view and checks the outline colour at the marker centre, and its absence far from it. */
    private void checkOverlayAtMarker(Path png) throws Exception {
        // the snapshot and the fit are taken together on the FX thread
        double[] uv = fx(() -> {
            window.controller().saveOverlay(png);
            FrameResult f = window.context().model().getFrameResult();
            ImageFit fit = window.controller().live().surface().fit();
            var m = f.pose().marker();
            return new double[] {fit.x(m.u()), fit.y(m.v()), fit.x(m.u() > 160 ? 10 : 310), fit.y(m.v() > 120 ? 30 : 230)};
        });
        RgbU8 img = ImageFiles.read(png);
        java.nio.file.Files.createDirectories(Path.of("target/gui-test-output"));
        java.nio.file.Files.copy(png, Path.of("target/gui-test-output").resolve(png.getFileName()), java.nio.file.StandardCopyOption.REPLACE_EXISTING);
        assertThat(magentaNear(img, uv[0], uv[1])).as("overlay colour at the marker centre (%.1f, %.1f) in %s", uv[0], uv[1], png).isTrue();
        assertThat(magentaNear(img, uv[2], uv[3])).as("no overlay far from the marker").isFalse();
    }

    static boolean magentaNear(RgbU8 img, double x, double y) {
        for (int dy = -1; dy <= 1; dy++) for (int dx = -1; dx <= 1; dx++) {
            int px = (int) Math.floor(x) + dx, py = (int) Math.floor(y) + dy;
            if (px < 0 || py < 0 || px >= img.width || py >= img.height) continue;
            int i = img.index(px, py);
            int r = img.data[i] & 0xFF, g = img.data[i + 1] & 0xFF, b = img.data[i + 2] & 0xFF;
            if (r > 200 && g < 90 && b > 200) return true;
        }
        return false;
    }
}

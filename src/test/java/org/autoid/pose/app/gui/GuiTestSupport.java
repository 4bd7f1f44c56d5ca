package org.autoid.pose.app.gui;

import javafx.geometry.Bounds;
import javafx.scene.Node;
import javafx.scene.Scene;
import javafx.scene.control.ScrollPane;
import org.testfx.api.FxRobot;
import javafx.stage.Stage;
import org.autoid.pose.adapter.image.ImageFiles;
import org.autoid.pose.app.gui.view.FxImages;
import org.autoid.pose.core.vision.image.RgbU8;
import org.autoid.pose.app.gui.model.FrameResult;
import org.autoid.pose.core.pose.FrameStatus;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.extension.ExtendWith;
import org.testfx.framework.junit5.ApplicationExtension;
import org.testfx.util.WaitForAsyncUtils;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.Callable;
import java.util.concurrent.TimeUnit;
import java.util.function.Predicate;

/** Opens the main window on the simulator under Monocle for each test; helpers to wait and read on the FX thread. */
@ExtendWith(ApplicationExtension.class)
abstract class GuiTestSupport {
    /** The shortest deadline of a wait: generous, since a wait ends as soon as its condition holds. */
    static final double MIN_DEADLINE_S = 60;
    protected MainWindow window;
    protected Stage stage;

    protected GuiOptions options() { return GuiOptions.defaults().withFps(8); }

    /** Subclasses call this from their own {@code @Start} method (TestFX only looks at the test class's declared methods). */
    void open(Stage stage) {
        this.stage = stage;
        window = MainWindow.open(stage, options());
    }

    @AfterEach
    void closeWindow() throws Exception {
        WaitForAsyncUtils.asyncFx(() -> { window.close(); stage.close(); }).get(60, TimeUnit.SECONDS);
    }

    static <T> T fx(Callable<T> c) {
        try {
            return WaitForAsyncUtils.asyncFx(c).get(60, TimeUnit.SECONDS);
        } catch (Exception e) {
            throw new AssertionError("FX call failed: " + e, e);
        }
    }

    static void fxRun(Runnable r) { fx(() -> { r.run(); return null; }); }

    /** Writes an image file (PNG). */
    interface PngWriter { void write(RgbU8 img, Path file) throws IOException; }

    /**
     * Writes a snapshot of {@code scene} to target/gui-screenshots/{@code name}; with
     * {@code -Dgui.screenshots=docs/img} also there (how docs/img's window pictures were made).
     */
    static void shoot(Scene scene, String name) throws IOException { shoot(scene, name, ImageFiles::write); }

    /** As {@link #shoot}, in 256 colours: a few times smaller (the camera images' noise does not survive). */
    static void shootSmall(Scene scene, String name) throws IOException { shoot(scene, name, PalettePng::write); }

    private static void shoot(Scene scene, String name, PngWriter writer) throws IOException {
        RgbU8 rgb = FxImages.toRgb(fx(() -> scene.snapshot(null)));
        Path out = Path.of("target/gui-screenshots");
        Files.createDirectories(out);
        writer.write(rgb, out.resolve(name));
        String docs = System.getProperty("gui.screenshots");
        if (docs != null && !docs.isBlank()) {
            Files.createDirectories(Path.of(docs));
            writer.write(rgb, Path.of(docs).resolve(name));
        }
    }

    /**
     * Polls {@code cond} on the FX thread until it holds. The deadline is the test's figure for an idle
     * machine stretched to at least {@link #MIN_DEADLINE_S}: it costs nothing when the condition comes,
     * and CI runs on a loaded 2-core machine where a frame can take seconds (a 15 s wait for the
     * first pose timed out once under load).
     */
    static void waitUntil(String what, double seconds, Callable<Boolean> cond) {
        double deadline = Math.max(MIN_DEADLINE_S, 4 * seconds);
        try {
            WaitForAsyncUtils.waitFor((long) (deadline * 1000), TimeUnit.MILLISECONDS, () -> fx(cond));
        } catch (java.util.concurrent.TimeoutException e) {
            throw new AssertionError("timed out after " + deadline + " s waiting for " + what);
        }
    }

    /** Waits for a frame that satisfies {@code p} and returns it. */
    FrameResult waitForFrame(String what, double seconds, Predicate<FrameResult> p) {
        waitUntil(what, seconds, () -> { FrameResult f = window.context().model().getFrameResult(); return f != null && p.test(f); });
        return fx(() -> window.context().model().getFrameResult());
    }

    FrameResult waitForPose(double seconds) {
        return waitForFrame("a frame with a pose", seconds, f -> f.pose().status() == FrameStatus.OK);
    }

    /**
     * Clicks {@code node} as a user would, first scrolling the side panel's {@link ScrollPane} so the
     * node is in view: the panel's content grows with what the window shows (PML, reader state),
     * and a button below the fold is not clickable even though a user would simply scroll to it.
     */
    static void click(FxRobot robot, Node node) {
        // the panel may grow again between the check and the click (a PML or reader line appearing), moving the node
        // out of view: TestFX then refuses the click (bounds not visible), and the user would scroll again, so do we
        long deadline = System.nanoTime() + 60_000_000_000L;
        while (true) {
            fxRun(() -> scrollIntoView(node));
            waitUntil("the button to be in view", 60, () -> inView(node));
            try {
                robot.clickOn(node);
                return;
            } catch (RuntimeException e) {
                boolean moved = e.getCause() instanceof org.testfx.service.locator.BoundsLocatorException;
                if (!moved || System.nanoTime() > deadline) throw e;
            }
        }
    }

    private static void scrollIntoView(Node node) {
        for (Node p = node.getParent(); p != null; p = p.getParent()) {
            if (p instanceof ScrollPane sp && sp.getContent() != null) {
                Node content = sp.getContent();
                Bounds b = content.sceneToLocal(node.localToScene(node.getBoundsInLocal()));
                double extra = content.getBoundsInLocal().getHeight() - sp.getViewportBounds().getHeight();
                if (extra > 0) {
                    double top = b.getMinY() - (sp.getViewportBounds().getHeight() - b.getHeight()) / 2;
                    sp.setVvalue(sp.getVmin() + (sp.getVmax() - sp.getVmin()) * Math.max(0, Math.min(1, top / extra)));
                }
                sp.layout();
            }
        }
    }

    private static boolean inView(Node node) {
        Scene scene = node.getScene();
        Bounds b = node.localToScene(node.getBoundsInLocal());
        for (Node p = node.getParent(); p != null; p = p.getParent()) {
            if (p instanceof ScrollPane sp) {
                Bounds v = sp.localToScene(sp.getLayoutBounds());
                if (b.getMinY() < v.getMinY() || b.getMaxY() > v.getMaxY()) return false;
            }
        }
        return scene != null && b.getMinY() >= 0 && b.getMaxY() <= scene.getHeight();
    }
}

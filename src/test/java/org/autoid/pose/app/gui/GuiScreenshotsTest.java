package org.autoid.pose.app.gui;

import javafx.stage.Stage;
import org.junit.jupiter.api.Test;
import org.testfx.framework.junit5.Start;

import static org.assertj.core.api.Assertions.assertThat;

/**
 * Themes, the pipeline view, and the README's screenshots. Screenshots go to target/gui-screenshots;
 * with {@code -Dgui.screenshots=docs/img} they are also written there (how docs/img was made).
 */
class GuiScreenshotsTest extends GuiTestSupport {
    @Start void start(Stage s) { open(s); }

    @Override protected GuiOptions options() { return super.options(); }

    private void shoot(String name) throws Exception { shoot(stage.getScene(), name); }

    @Test
    void themesPipelineAndScreenshots() throws Exception {
        fxRun(() -> { stage.setWidth(1040); stage.setHeight(660); });
        waitForPose(15);
        Thread.sleep(300);
        shoot("gui-main.png");
        // dark theme: the palette sheet changes and so does the root's background
        fxRun(() -> window.controller().setTheme(Themes.DARK));
        assertThat(fx(() -> Themes.of(stage.getScene()))).isEqualTo(Themes.DARK);
        assertThat(fx(() -> stage.getScene().getStylesheets().stream().anyMatch(s -> s.endsWith("dark.css")))).isTrue();
        fxRun(() -> window.controller().setTheme(Themes.LIGHT));
        assertThat(fx(() -> Themes.of(stage.getScene()))).isEqualTo(Themes.LIGHT);
        // the pipeline view computes its trace when shown
        PipelineController p = window.controller().pipeline();
        fxRun(() -> window.controller().tabs().getSelectionModel().select(window.controller().pipelineTab()));
        waitUntil("a pipeline trace", 10, () -> p.tracesShown() > 0 && p.trace().marker() != null);
        var t = fx(p::trace);
        assertThat(t.marker().side()).isEqualTo(1);
        assertThat(t.bar()).isNotNull();
        assertThat(t.bar().holes()).isBetween(1, 3);
        assertThat(t.threshold().value()).isBetween(1, 254);
        assertThat(t.collectionCount()).isGreaterThan(0);
        fxRun(() -> p.stages().getSelectionModel().select(5)); // filled bar with moments
        Thread.sleep(300);
        shoot("gui-pipeline.png");
        fxRun(() -> p.stages().getSelectionModel().select(2)); // histogram
        Thread.sleep(300);
        shoot("gui-histogram.png");
    }
}

package org.autoid.pose.app.cli;

import org.junit.jupiter.api.Test;

import java.io.ByteArrayOutputStream;
import java.io.InputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;

import static org.assertj.core.api.Assertions.assertThat;

/** Non-GUI modes never load a JavaFX class; the help names the window. Runs the launcher in a child JVM. */
class LauncherModesTest {
    private static String run(String... args) throws Exception {
        List<String> cmd = new ArrayList<>(List.of(Path.of(System.getProperty("java.home"), "bin", "java").toString(),
                "-verbose:class", "-Djava.awt.headless=true", "-cp", System.getProperty("java.class.path"), "org.autoid.pose.Launcher"));
        cmd.addAll(List.of(args));
        Process p = new ProcessBuilder(cmd).redirectErrorStream(true).start();
        p.getOutputStream().close();
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        try (InputStream in = p.getInputStream()) { in.transferTo(out); }
        assertThat(p.waitFor(60, TimeUnit.SECONDS)).isTrue();
        return out.toString(StandardCharsets.UTF_8);
    }

    @Test
    void helpAndBatchDoNotTouchJavaFx() throws Exception {
        String help = run("--help");
        assertThat(help).contains("operator's window").contains("batch").contains("reader-sim");
        assertThat(help).doesNotContain("javafx.").doesNotContain("org.autoid.pose.app.gui");
        String batch = run("--batch", "/no/such.png", "--camera", "/no/camera.json", "--pml", "/no/box.pml");
        assertThat(batch).contains("pose batch:");
        assertThat(batch).doesNotContain("javafx.").doesNotContain("org.autoid.pose.app.gui");
    }
}

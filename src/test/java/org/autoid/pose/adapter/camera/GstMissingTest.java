package org.autoid.pose.adapter.camera;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.TimeUnit;

import static org.assertj.core.api.Assertions.assertThat;

/**
 * GStreamer not installed, as on a machine without the Debian packages: a child JVM whose JNA is told to
 * look for native libraries only in an empty folder. The source fails with one line naming the packages,
 * never a JNA stack trace.
 */
class GstMissingTest {
    @TempDir
    Path empty;

    /** Run in the child JVM: grabs from a pipeline and prints what came back. */
    public static final class Probe {
        public static void main(String[] args) throws Exception {
            try (GstFrameSource s = GstFrameSource.pipeline("videotestsrc")) {
                s.grab();
                System.out.println("GRABBED");
            } catch (FrameSourceException e) {
                System.out.println(e.kind() + ": " + e.getMessage());
            }
        }
    }

    @Test
    void aMissingGstreamerIsOneLineNamingTheDebianPackages() throws Exception {
        Process p = new ProcessBuilder(List.of(Path.of(System.getProperty("java.home"), "bin", "java").toString(),
                "-Djna.library.path=" + empty, "-Djna.platform.library.path=" + empty,
                "-cp", System.getProperty("java.class.path"), Probe.class.getName())).redirectErrorStream(true).start();
        String out = new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8);
        assertThat(p.waitFor(120, TimeUnit.SECONDS)).isTrue();
        List<String> lines = out.lines().filter(l -> !l.isBlank()).toList();
        assertThat(lines).as(out).hasSize(1);
        assertThat(lines.get(0)).startsWith("UNAVAILABLE: GStreamer 1.x cannot be loaded").contains(GstRuntime.DEBIAN_PACKAGES);
    }
}

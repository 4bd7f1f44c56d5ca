package org.autoid.pose.app.cli;

import org.junit.jupiter.api.Test;

import java.io.ByteArrayOutputStream;
import java.io.InputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;

import static org.assertj.core.api.Assertions.assertThat;

/**
 * The batch's JSON does not depend on the machine's locale: the README's batch command on
 * {@code samples/} in a child JVM started with a German locale (decimal comma) gives the same
 * bytes as in one started with the default locale. A child JVM, because the default locale is
 * read at startup and formatting code may cache it.
 */
class BatchLocaleTest {
    private static byte[] batch(String... jvmOptions) throws Exception {
        List<String> cmd = new ArrayList<>(List.of(Path.of(System.getProperty("java.home"), "bin", "java").toString()));
        cmd.addAll(List.of(jvmOptions));
        cmd.addAll(List.of("-Djava.awt.headless=true", "-cp", System.getProperty("java.class.path"), "org.autoid.pose.Launcher",
                "--batch", "samples", "--camera", "samples/camera.json", "--pml", "samples/box.pml"));
        Process p = new ProcessBuilder(cmd).redirectError(ProcessBuilder.Redirect.DISCARD).start();
        p.getOutputStream().close();
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        try (InputStream in = p.getInputStream()) { in.transferTo(out); }
        assertThat(p.waitFor(120, TimeUnit.SECONDS)).as("batch finished").isTrue();
        assertThat(p.exitValue()).as("batch exit code with %s", List.of(jvmOptions)).isZero();
        return out.toByteArray();
    }

    @Test
    void germanLocaleWritesTheSameJsonBytes() throws Exception {
        long images;
        try (var files = Files.list(Path.of("samples"))) {
            images = files.filter(f -> f.getFileName().toString().endsWith(".png")).count();
        }
        byte[] plain = batch();
        byte[] german = batch("-Duser.language=de", "-Duser.country=DE");
        String text = new String(plain, StandardCharsets.UTF_8);
        assertThat(text.lines().filter(l -> l.startsWith("{\"image\":")).count()).as("one JSON line per image").isEqualTo(images);
        // messages carry decimals (module sizes, fits, rejection reasons): the lines a locale could change
        assertThat(text).containsPattern("\"message\":\"[^\"]*\\d\\.\\d");
        assertThat(new String(german, StandardCharsets.UTF_8)).isEqualTo(text);
        assertThat(german).isEqualTo(plain);
    }
}

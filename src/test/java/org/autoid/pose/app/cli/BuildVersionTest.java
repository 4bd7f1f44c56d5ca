package org.autoid.pose.app.cli;

import org.junit.jupiter.api.Test;
import picocli.CommandLine;

import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.charset.StandardCharsets;
import java.util.Properties;

import static org.assertj.core.api.Assertions.assertThat;

class BuildVersionTest {
    static String run(String... args) {
        CommandLine cl = PoseCommand.commandLine();
        StringWriter out = new StringWriter();
        cl.setOut(new PrintWriter(out));
        assertThat(PoseCommand.run(cl, args)).isZero();
        return out.toString().strip();
    }

    /** The commit of the checkout the tests run in (CI: a clean clone), or null without git. */
    static String head() {
        try {
            Process p = new ProcessBuilder("git", "rev-parse", "HEAD").redirectErrorStream(true).start();
            String s = new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8).strip();
            return p.waitFor() == 0 ? s : null;
        } catch (Exception e) {
            return null;
        }
    }

    @Test
    void versionNamesThePomVersionAndTheCommitBuilt() {
        String v = run("--version");
        String pomVersion = System.getProperty("pose.version");
        if (pomVersion != null) assertThat(v).startsWith("pose " + pomVersion + " (commit ");
        String head = head();
        // the checkout's own commit: built and tested from the same HEAD (in CI a clean clone, here a linked worktree)
        if (head != null && head.matches("[0-9a-f]{40}")) assertThat(v).matches("pose \\d+\\.\\d+\\.\\d+\\S* \\(commit " + head + ", \\S+\\)");
        else assertThat(v).matches("pose \\S+ \\(commit (unknown: built outside a git checkout|[0-9a-f]{40}, \\S+)\\)");
        assertThat(run("station", "--version")).isEqualTo(v);
    }

    @Test
    void withoutAGitCheckoutTheVersionSaysTheCommitIsUnknown() {
        Properties p = new Properties();
        p.setProperty("version", "1.2.3");
        assertThat(BuildVersion.line(p)).isEqualTo("pose 1.2.3 (commit unknown: built outside a git checkout)");
        p.setProperty("commit", "${pose.git.commit}"); // what the build writes when git found no checkout
        assertThat(BuildVersion.line(p)).isEqualTo("pose 1.2.3 (commit unknown: built outside a git checkout)");
        p.setProperty("commit", "0123456789abcdef0123456789abcdef01234567 2026-12-18T08:00:00+00:00");
        assertThat(BuildVersion.line(p)).isEqualTo("pose 1.2.3 (commit 0123456789abcdef0123456789abcdef01234567, 2026-12-18T08:00:00+00:00)");
    }
}

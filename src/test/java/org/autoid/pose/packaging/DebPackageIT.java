package org.autoid.pose.packaging;

import org.autoid.pose.adapter.camera.GstRuntime;
import org.autoid.pose.app.cli.PoseCommand;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import picocli.CommandLine;

import java.io.IOException;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.concurrent.TimeUnit;
import java.util.stream.Stream;

import static org.assertj.core.api.Assertions.assertThat;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

/**
 * The Debian package that {@code mvn -B -P deb verify} has just built (issue 19), taken apart with
 * dpkg-deb, never installed: its files, its control data and maintainer scripts, the launcher run
 * from the unpacked tree with no JDK on the PATH, and the systemd units checked by systemd-analyze.
 */
class DebPackageIT {
    static final Path TARGET = Path.of(System.getProperty("pose.target", "target"));
    static final Path SAMPLES = Path.of("samples").toAbsolutePath();
    static final String UNITS = "lib/systemd/system/";

    @TempDir
    static Path tmp;
    static Path deb, root;

    record Result(int code, String out, String err) {}

    /** Runs a command to its end (generous deadline: the machine may be loaded), output kept in files. */
    static Result exec(List<String> cmd, java.util.function.Consumer<ProcessBuilder> setup) throws Exception {
        Path out = Files.createTempFile(tmp, "out", ".txt"), err = Files.createTempFile(tmp, "err", ".txt");
        ProcessBuilder pb = new ProcessBuilder(cmd).redirectOutput(out.toFile()).redirectError(err.toFile());
        setup.accept(pb);
        Process p = pb.start();
        if (!p.waitFor(5, TimeUnit.MINUTES)) {
            p.destroyForcibly();
            throw new AssertionError(cmd + " still running after 5 minutes");
        }
        return new Result(p.exitValue(), Files.readString(out), Files.readString(err));
    }

    static Result exec(String... cmd) throws Exception {
        return exec(List.of(cmd), pb -> { });
    }

    @BeforeAll
    static void unpack() throws Exception {
        try (Stream<Path> s = Files.list(TARGET)) {
            List<Path> debs = s.filter(p -> p.getFileName().toString().matches("pose_.*_amd64\\.deb")).toList();
            assertThat(debs).as("the package built by mvn -P deb package in " + TARGET).hasSize(1);
            deb = debs.get(0);
        }
        root = tmp.resolve("root");
        Result x = exec("dpkg-deb", "-x", deb.toString(), root.toString());
        assertThat(x.code()).as(x.err()).isZero();
    }

    @Test
    void thePackageHoldsTheLauncherTheRuntimeTheDesktopEntryAndTheUnits() throws Exception {
        Result r = exec("dpkg-deb", "--contents", deb.toString());
        assertThat(r.code()).as(r.err()).isZero();
        List<String> paths = new ArrayList<>();
        for (String line : r.out().split("\n")) {
            int dot = line.indexOf(" ./");
            if (dot >= 0) paths.add(line.substring(dot + 1));
        }
        assertThat(paths).contains("./opt/pose/bin/pose", "./opt/pose/lib/app/pose.jar", "./opt/pose/lib/app/pose.cfg",
                "./opt/pose/lib/runtime/release", "./opt/pose/lib/runtime/lib/server/libjvm.so", "./opt/pose/lib/runtime/lib/modules",
                "./opt/pose/lib/pose-pose.desktop", "./opt/pose/lib/pose.png",
                "./usr/bin/pose -> /opt/pose/bin/pose",
                "./" + UNITS + "pose-station@.service", "./" + UNITS + "pose-site.service",
                "./usr/share/doc/pose/examples/station-example.conf", "./usr/share/doc/pose/install.md");
        // the runtime is jlink's: JDK modules only (JavaFX runs from the jar), trimmed
        String release = Files.readString(root.resolve("opt/pose/lib/runtime/release"));
        assertThat(release).contains("java.base").contains("java.desktop").contains("jdk.unsupported").doesNotContain("jdk.compiler")
                .doesNotContain("javafx");
        assertThat(paths).noneMatch(p -> p.startsWith("./opt/pose/lib/runtime/bin/javac"));
    }

    @Test
    void itsVersionIsThePomsAndItsScriptsMakeThePoseUser() throws Exception {
        String pom = System.getProperty("pose.version");
        assertThat(pom).as("pose.version from the POM (failsafe)").isNotBlank();
        Result f = exec("dpkg-deb", "--field", deb.toString(), "Package", "Version", "Depends");
        assertThat(f.out()).contains("Package: pose\n").contains("Version: " + pom.replace('-', '~') + "-1\n").contains("adduser");
        Path ctl = tmp.resolve("control");
        assertThat(exec("dpkg-deb", "-e", deb.toString(), ctl.toString()).code()).isZero();
        String postinst = Files.readString(ctl.resolve("postinst")), postrm = Files.readString(ctl.resolve("postrm"));
        assertThat(postinst).contains("adduser --quiet --system --group --home /var/lib/pose").contains("for g in dialout video")
                .contains("install -d -m 0750 -o root -g pose /etc/pose").contains("xdg-desktop-menu install /opt/pose/lib/pose-pose.desktop");
        assertThat(postrm).contains("purge)").contains("deluser --quiet --system pose");
        for (String s : List.of("postinst", "prerm", "postrm", "preinst")) {
            Result n = exec("sh", "-n", ctl.resolve(s).toString());
            assertThat(n.code()).as(s + ": " + n.err()).isZero();
        }
    }

    /**
     * GStreamer is what {@code --camera-url rtsp://…} and {@code --camera-pipeline} load: recommended
     * (apt installs it by default, {@code --no-install-recommends} leaves it out), never a dependency,
     * and the same packages {@link GstRuntime#DEBIAN_PACKAGES} tells a user to install when it is missing;
     * likewise the webcam driver's libv4l-0.
     */
    @Test
    void itRecommendsTheGStreamerPackagesTheCamerasNeed() throws Exception {
        Path ctl = tmp.resolve("control-recommends");
        assertThat(exec("dpkg-deb", "-e", deb.toString(), ctl.toString()).code()).isZero();
        String control = Files.readString(ctl.resolve("control"));
        List<String> recommends = Arrays.stream(field(control, "Recommends").split(",")).map(String::strip).toList();
        List<String> wanted = new java.util.ArrayList<>(List.of(GstRuntime.DEBIAN_PACKAGES.split(" ")));
        wanted.add(org.autoid.pose.adapter.camera.WebcamFrameSource.DEBIAN_PACKAGE);
        assertThat(recommends).containsExactlyInAnyOrderElementsOf(wanted);
        assertThat(field(control, "Depends")).contains("adduser").doesNotContain("gstreamer").doesNotContain("libv4l");
    }

    /** One field of a control file (its continuation lines joined); fails when it is missing. */
    static String field(String control, String name) {
        StringBuilder value = null;
        for (String line : control.split("\n")) {
            if (value != null && (line.startsWith(" ") || line.startsWith("\t"))) value.append(' ').append(line.strip());
            else if (value != null) break;
            else if (line.startsWith(name + ":")) value = new StringBuilder(line.substring(name.length() + 1).strip());
        }
        assertThat(value).as("field " + name + " in the control file:\n" + control).isNotNull();
        return value.toString();
    }

    @Test
    void theDesktopEntryOpensTheWindowUnderItsNameWithTheMarkerIcon() throws Exception {
        String entry = Files.readString(root.resolve("opt/pose/lib/pose-pose.desktop"));
        assertThat(entry).contains("Name=Pose station\n").contains("Exec=/opt/pose/bin/pose\n") // no arguments: the window
                .contains("Icon=/opt/pose/lib/pose.png\n").contains("Type=Application\n");
        assertThat(Files.readAllBytes(root.resolve("opt/pose/lib/pose.png"))).isEqualTo(Files.readAllBytes(Path.of("src/deb/resources/pose.png")));
    }

    /** The unpacked launcher with an empty PATH and no JAVA_HOME: only its own runtime can run it. */
    static Result launcher(String... args) throws Exception {
        Path empty = Files.createDirectories(tmp.resolve("empty-path"));
        List<String> cmd = new ArrayList<>(List.of(root.resolve("opt/pose/bin/pose").toString()));
        cmd.addAll(List.of(args));
        return exec(cmd, pb -> {
            pb.environment().clear();
            pb.environment().put("PATH", empty.toString());
            pb.environment().put("HOME", tmp.toString());
        });
    }

    static String inProcess(String... args) {
        CommandLine cl = PoseCommand.commandLine();
        StringWriter out = new StringWriter();
        cl.setOut(new PrintWriter(out));
        assertThat(PoseCommand.run(cl, args)).isZero();
        return out.toString();
    }

    @Test
    void theUnpackedLauncherPrintsItsVersionAndRunsABatchWithNoJdkOnThePath() throws Exception {
        Result v = launcher("--version");
        assertThat(v.code()).as(v.err()).isZero();
        assertThat(v.out()).startsWith("pose " + System.getProperty("pose.version") + " (commit ").isEqualTo(inProcess("--version"));

        Path viaPackage = tmp.resolve("package.jsonl"), viaJar = tmp.resolve("jar.jsonl");
        Result b = launcher("--batch", SAMPLES.toString(), "--camera", SAMPLES.resolve("camera.json").toString(),
                "--pml", SAMPLES.resolve("box.pml").toString(), "--out", viaPackage.toString(), "--quiet");
        assertThat(b.code()).as(b.err()).isZero();
        assertThat(b.err()).contains("images:").contains(" ok");
        inProcess("--batch", SAMPLES.toString(), "--camera", SAMPLES.resolve("camera.json").toString(),
                "--pml", SAMPLES.resolve("box.pml").toString(), "--out", viaJar.toString(), "--quiet");
        assertThat(Files.readString(viaPackage)).contains("\"status\":\"ok\"").isEqualTo(Files.readString(viaJar));
    }

    @Test
    void systemdAcceptsTheUnits() throws Exception {
        boolean present;
        try {
            present = exec("systemd-analyze", "--version").code() == 0;
        } catch (IOException e) {
            present = false;
        }
        assumeTrue(present, "systemd-analyze not installed: the units are not verified (Debian: apt-get install systemd)");
        for (String unit : List.of("pose-station@.service", "pose-site.service")) {
            // --root: ExecStart's /opt/pose/bin/pose is looked up in the unpacked tree; only these units, not the
            // targets they order against (absent from the tree), are verified.
            Result r = exec("systemd-analyze", "--root=" + root, "--recursive-errors=no", "--man=no", "verify", root.resolve(UNITS + unit).toString());
            assertThat(r.code()).as(unit + ": " + r.err() + r.out()).isZero();
            assertThat(r.err() + r.out()).as(unit).isEmpty();
        }
        String station = Files.readString(root.resolve(UNITS + "pose-station@.service"));
        assertThat(station).contains("ExecStart=/opt/pose/bin/pose station --config /etc/pose/station-%i.conf\n").contains("User=pose\n")
                .contains("SupplementaryGroups=dialout video\n").contains("Restart=on-failure\n").contains("RestartSec=15s\n")
                .contains("StartLimitIntervalSec=0\n").contains("RestartPreventExitStatus=2\n")
                .contains("StandardOutput=journal\n");
        assertThat(Files.readString(root.resolve(UNITS + "pose-site.service"), StandardCharsets.UTF_8))
                .contains("ExecStart=/opt/pose/bin/pose site --config /etc/pose/site.conf\n").contains("User=pose\n");
    }
}

package org.autoid.pose.testing;

import org.junit.jupiter.api.Assertions;
import org.junit.jupiter.api.Assumptions;

import java.io.File;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.net.DatagramSocket;
import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.net.ServerSocket;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

/**
 * Real external programs for tests (dnsmasq, socat, ...). A missing tool skips the test with a
 * clear message, except under {@code CI=true}, where it fails: CI ({@code .ci/run}) installs them.
 */
public final class Tools {
    private Tools() {}

    /** The tool's executable; skips (or, under CI=true, fails) the calling test when it is missing. */
    public static Path requireTool(String name) {
        return find(name).orElseGet(() -> {
            String msg = "'" + name + "' is not installed (not on PATH, /usr/sbin or /sbin); "
                    + "install it (Debian: see .ci/run) to run this test";
            if ("true".equalsIgnoreCase(System.getenv("CI"))) {
                return Assertions.fail("CI=true and " + msg);
            }
            Assumptions.abort("skipped: " + msg);
            return null;
        });
    }

    public static java.util.Optional<Path> find(String name) {
        List<String> dirs = new ArrayList<>(List.of(System.getenv().getOrDefault("PATH", "").split(File.pathSeparator)));
        dirs.addAll(List.of("/usr/sbin", "/sbin", "/usr/local/sbin"));
        for (String d : dirs) {
            if (d.isEmpty()) continue;
            Path p = Path.of(d, name);
            if (Files.isRegularFile(p) && Files.isExecutable(p)) return java.util.Optional.of(p);
        }
        return java.util.Optional.empty();
    }

    /** A UDP port on 127.0.0.1 that was free a moment ago. */
    public static int freeUdpPort() {
        try (DatagramSocket s = new DatagramSocket(new InetSocketAddress(InetAddress.getLoopbackAddress(), 0))) {
            return s.getLocalPort();
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    /** A TCP port on 127.0.0.1 that was free a moment ago. */
    public static int freeTcpPort() {
        try (ServerSocket s = new ServerSocket(0, 1, InetAddress.getLoopbackAddress())) {
            return s.getLocalPort();
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }
}

package org.autoid.pose.testing;

import org.junit.jupiter.api.Assumptions;

import java.io.File;
import java.nio.file.Files;
import java.nio.file.Path;

/** Test helper: tests that drive real external programs (socat, dnsmasq) call {@link #requireTool}. */
public final class Tools {
    private Tools() {}

    /**
     * Makes sure the program {@code name} is on the PATH. If it is not: under {@code CI=true}
     * the test fails (CI must install it, see {@code .ci/run}); elsewhere the test is skipped,
     * with a message saying what to install.
     */
    public static void requireTool(String name) {
        if (onPath(name)) return;
        String message = "'" + name + "' is not on the PATH; install it (Debian: apt-get install "
                + debianPackage(name) + ") to run this test";
        if ("true".equalsIgnoreCase(System.getenv("CI"))) {
            throw new AssertionError(message + " (failing because CI=true)");
        }
        Assumptions.abort(message + " (skipped; set CI=true to make this a failure)");
    }

    static boolean onPath(String name) {
        String path = System.getenv("PATH");
        if (path == null) return false;
        for (String dir : path.split(File.pathSeparator)) {
            if (dir.isEmpty()) continue;
            Path p = Path.of(dir, name);
            if (Files.isRegularFile(p) && Files.isExecutable(p)) return true;
        }
        return false;
    }

    private static String debianPackage(String name) {
        return switch (name) {
            case "dnsmasq" -> "dnsmasq-base";
            default -> name;
        };
    }
}

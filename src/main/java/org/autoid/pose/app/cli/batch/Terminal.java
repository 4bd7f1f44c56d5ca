package org.autoid.pose.app.cli.batch;

import java.nio.file.Files;
import java.nio.file.Path;

/** Whether standard error is a terminal (Java 17 cannot ask directly). */
final class Terminal {
    private Terminal() {}

    static boolean stderrIsTerminal() {
        try {
            // Linux: fd 2 links to /dev/pts/N or /dev/ttyN when it is a terminal.
            String target = Files.readSymbolicLink(Path.of("/proc/self/fd/2")).toString();
            return target.startsWith("/dev/pts/") || target.startsWith("/dev/tty");
        } catch (Exception e) {
            return System.console() != null;
        }
    }
}

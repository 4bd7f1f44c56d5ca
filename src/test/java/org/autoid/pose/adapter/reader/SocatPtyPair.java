package org.autoid.pose.adapter.reader;

import org.autoid.pose.testing.Tools;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.TimeUnit;

/**
 * A linked pseudo-terminal pair made by socat: what is written to one end is read from the
 * other, like two serial ports joined by a null-modem cable. Killing socat is the test's
 * "cable pulled" (for a USB-serial adapter the device node vanishes, as the pty links do).
 */
public final class SocatPtyPair implements AutoCloseable {
    private final Path dir;
    private Process process;

    public SocatPtyPair(Path dir) throws IOException, InterruptedException {
        Tools.requireTool("socat");
        this.dir = dir;
        start();
    }

    /** The driver's end. */
    public String hostEnd() {
        return dir.resolve("A").toString();
    }

    /** The simulated reader's end. */
    public String deviceEnd() {
        return dir.resolve("B").toString();
    }

    public void start() throws IOException, InterruptedException {
        Files.deleteIfExists(dir.resolve("A"));
        Files.deleteIfExists(dir.resolve("B"));
        process = new ProcessBuilder("socat", "-d", "-d",
                "pty,raw,echo=0,link=" + hostEnd(), "pty,raw,echo=0,link=" + deviceEnd())
                .redirectErrorStream(true).redirectOutput(dir.resolve("socat.log").toFile()).start();
        long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(5);
        while (!(Files.exists(dir.resolve("A")) && Files.exists(dir.resolve("B")))) {
            if (!process.isAlive()) throw new IOException("socat exited: " + Files.readString(dir.resolve("socat.log")));
            if (System.nanoTime() > deadline) throw new IOException("socat did not create its pty links in 5 s");
            Thread.sleep(10);
        }
    }

    /** Kills socat: both pty ends go away, like a pulled USB-serial adapter. */
    public void kill() throws InterruptedException {
        if (process == null) return;
        process.destroyForcibly();
        process.waitFor(5, TimeUnit.SECONDS);
        process = null;
    }

    @Override
    public void close() throws InterruptedException {
        kill();
    }
}

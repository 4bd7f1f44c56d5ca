package org.autoid.pose.adapter.mqtt;

import java.io.IOException;
import java.net.InetSocketAddress;
import java.net.Socket;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.List;
import java.util.Locale;

/**
 * A local Eclipse Mosquitto ({@code mosquitto}, Debian package {@code mosquitto}) on a loopback
 * port, for tests and the bench: its own config and persistence folder, so it can be stopped
 * (SIGTERM: saves its state), killed (SIGKILL: loses what it had not saved) and started again on
 * the same port with the same sessions.
 */
public final class MosquittoBroker implements AutoCloseable {
    private final Path executable;
    private final Path dir;
    private final int port;
    private Process process;

    /**
     * @param passwordFile a {@code mosquitto_passwd} file (then anonymous clients are refused), or null
     */
    public MosquittoBroker(Path executable, Path dir, int port, Path passwordFile) throws IOException {
        this.executable = executable;
        this.dir = dir;
        this.port = port;
        Files.createDirectories(dir);
        String conf = String.join("\n", List.of(
                "listener " + port + " 127.0.0.1",
                // run as whoever started it (as root mosquitto would switch to user 'mosquitto', who cannot read a private temp folder)
                "user " + System.getProperty("user.name"),
                passwordFile == null ? "allow_anonymous true" : "allow_anonymous false\npassword_file " + passwordFile.toAbsolutePath(),
                "persistence true",
                "persistence_location " + dir.toAbsolutePath() + "/",
                "autosave_interval 1",
                // a persistent session's queue while its subscriber is away (mosquitto's default, 1000, is 1 s of a 50-station site)
                "max_queued_messages 1000000",
                "max_inflight_messages 200",
                "log_dest file " + dir.toAbsolutePath().resolve("mosquitto.log"),
                "log_type error", "log_type warning", "log_type notice", ""));
        Files.writeString(dir.resolve("mosquitto.conf"), conf, StandardCharsets.UTF_8);
    }

    /** {@code mosquitto} on PATH, /usr/sbin or /sbin, if installed. */
    public static java.util.Optional<Path> find() {
        for (String d : (System.getenv().getOrDefault("PATH", "") + ":/usr/sbin:/sbin:/usr/local/sbin").split(":")) {
            if (d.isEmpty()) continue;
            Path p = Path.of(d, "mosquitto");
            if (Files.isRegularFile(p) && Files.isExecutable(p)) return java.util.Optional.of(p);
        }
        return java.util.Optional.empty();
    }

    public MqttUrl url() {
        return new MqttUrl("127.0.0.1", port, false);
    }

    public int port() {
        return port;
    }

    /** Starts it and waits until it accepts connections. */
    public synchronized void start() throws IOException, InterruptedException {
        if (process != null && process.isAlive()) return;
        process = new ProcessBuilder(executable.toString(), "-c", dir.resolve("mosquitto.conf").toString())
                .redirectErrorStream(true).redirectOutput(dir.resolve("mosquitto.out").toFile()).start();
        long end = System.nanoTime() + Duration.ofSeconds(30).toNanos();
        while (System.nanoTime() < end) {
            if (!process.isAlive()) throw new IOException("mosquitto exited with " + process.exitValue() + ": " + log());
            try (Socket s = new Socket()) {
                s.connect(new InetSocketAddress("127.0.0.1", port), 500);
                return;
            } catch (IOException notYet) {
                Thread.sleep(20);
            }
        }
        throw new IOException("mosquitto did not listen on port " + port + " within 30 s: " + log());
    }

    /** SIGTERM: it saves its sessions and queues, then exits. */
    public synchronized void stop() throws InterruptedException {
        if (process == null) return;
        process.destroy();
        process.waitFor();
    }

    /** SIGKILL: whatever it had not saved is gone. */
    public synchronized void kill() throws InterruptedException {
        if (process == null) return;
        process.destroyForcibly();
        process.waitFor();
    }

    public synchronized boolean isRunning() {
        return process != null && process.isAlive();
    }

    /** CPU seconds the running broker process has used (Linux /proc), or NaN. */
    public synchronized double cpuSeconds() {
        if (process == null || !process.isAlive()) return Double.NaN;
        try {
            String stat = Files.readString(Path.of("/proc", Long.toString(process.pid()), "stat"));
            String[] f = stat.substring(stat.lastIndexOf(')') + 2).split(" ");
            long ticks = Long.parseLong(f[11]) + Long.parseLong(f[12]); // utime, stime (fields 14, 15)
            return ticks / 100.0; // USER_HZ is 100 on Linux
        } catch (IOException | RuntimeException e) {
            return Double.NaN;
        }
    }

    public String log() {
        try {
            Path l = dir.resolve("mosquitto.log");
            String s = (Files.exists(l) ? Files.readString(l) : "") + Files.readString(dir.resolve("mosquitto.out"));
            return s.length() > 2000 ? s.substring(s.length() - 2000) : s;
        } catch (IOException e) {
            return "(no log: " + e.getMessage() + ")";
        }
    }

    @Override
    public void close() throws InterruptedException {
        kill();
    }

    @Override
    public String toString() {
        return String.format(Locale.ROOT, "mosquitto on 127.0.0.1:%d", port);
    }
}

package org.autoid.pose.app.cli;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import org.autoid.pose.adapter.reader.BriReader;
import org.autoid.pose.adapter.reader.BriReaderConfig;
import org.autoid.pose.adapter.reader.ReaderException;
import org.autoid.pose.adapter.reader.SocatPtyPair;
import org.autoid.pose.adapter.reader.TagRead;
import org.autoid.pose.adapter.reader.sim.BriSimulator;
import org.autoid.pose.adapter.reader.sim.SimTag;
import org.autoid.pose.adapter.reader.sim.SimTcpServer;
import org.autoid.pose.app.cli.options.ExitCodes;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;
import picocli.CommandLine;

import java.io.PrintWriter;
import java.io.StringWriter;
import java.net.ServerSocket;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.time.Instant;
import java.util.List;
import java.util.Set;
import java.util.concurrent.CompletableFuture;

import static org.assertj.core.api.Assertions.assertThat;

@Timeout(20)
class ReaderCliTest {
    static final String EPC = "3005FB63AC1F3681EC880468";

    record Run(int exit, String out, String err) {}

    static Run run(String... args) {
        return run(new StringWriter(), args);
    }

    /** {@code out} may be watched from another thread (StringWriter is synchronised). */
    static Run run(StringWriter out, String... args) {
        CommandLine cl = PoseCommand.commandLine();
        StringWriter err = new StringWriter();
        cl.setOut(new PrintWriter(out, true));
        cl.setErr(new PrintWriter(err, true));
        int exit = cl.execute(args);
        return new Run(exit, out.toString(), err.toString());
    }

    /** Runs on its own thread (not the common pool, which may have a single thread). */
    static <T> CompletableFuture<T> inThread(java.util.function.Supplier<T> work) {
        CompletableFuture<T> f = new CompletableFuture<>();
        Thread t = new Thread(() -> {
            try {
                f.complete(work.get());
            } catch (Throwable e) {
                f.completeExceptionally(e);
            }
        });
        t.setDaemon(true);
        t.start();
        return f;
    }

    static void awaitListening(int port) throws InterruptedException {
        long deadline = System.nanoTime() + Duration.ofSeconds(3).toNanos();
        while (System.nanoTime() < deadline) {
            try (java.net.Socket ignored = new java.net.Socket("127.0.0.1", port)) {
                return;
            } catch (java.io.IOException e) {
                Thread.sleep(20);
            }
        }
        throw new AssertionError("reader-sim did not listen on " + port + " within 3 s");
    }

    static int freePort() throws Exception {
        try (ServerSocket s = new ServerSocket(0, 1, java.net.InetAddress.getLoopbackAddress())) {
            return s.getLocalPort();
        }
    }

    @Test
    void readerPrintsArrivalsAndDeparturesAsJsonLines() throws Exception {
        try (BriSimulator sim = new BriSimulator(); SimTcpServer server = sim.listenTcp(0)) {
            sim.addTag(SimTag.of(EPC, 1));
            StringWriter out = new StringWriter();
            Thread mover = new Thread(() -> {
                long deadline = System.nanoTime() + Duration.ofSeconds(8).toNanos();
                while (!out.toString().contains("arrival") && System.nanoTime() < deadline) {
                    try {
                        Thread.sleep(10);
                    } catch (InterruptedException ignored) {
                        return;
                    }
                }
                sim.clearTags(); // the box leaves the field
            });
            mover.setDaemon(true);
            mover.start();
            Run r = run(out, "reader", "--tcp", "127.0.0.1:" + server.port(), "--period", "20", "--misses", "2",
                    "--timeout", "300", "--count", "2", "--duration", "10s");
            assertThat(r.exit()).as(r.err()).isEqualTo(ExitCodes.OK);
            List<String> lines = r.out().lines().toList();
            assertThat(lines).hasSize(2);
            ObjectMapper json = new ObjectMapper();
            JsonNode arrival = json.readTree(lines.get(0)), departure = json.readTree(lines.get(1));
            assertThat(arrival.get("event").asText()).isEqualTo("arrival");
            assertThat(arrival.get("epc").asText()).isEqualTo(EPC);
            assertThat(arrival.get("antenna").asInt()).isEqualTo(1);
            assertThat(Instant.parse(arrival.get("time").asText())).isBefore(Instant.now());
            assertThat(departure.get("event").asText()).isEqualTo("departure");
            assertThat(departure.get("epc").asText()).isEqualTo(EPC);
        }
    }

    @Test
    void readerExitsWithOneWhenTheCountIsNotReachedInTime() throws Exception {
        Run r = run("reader", "--tcp", "127.0.0.1:" + freePort(), "--count", "1", "--duration", "300ms", "--timeout", "100");
        assertThat(r.exit()).isEqualTo(ExitCodes.SOME_FAILED);
        assertThat(r.out()).isEmpty();
    }

    @Test
    void usageErrors() {
        assertThat(run("reader").exit()).isEqualTo(ExitCodes.USAGE);
        assertThat(run("reader", "--port", "/dev/null", "--tcp", "x").exit()).isEqualTo(ExitCodes.USAGE);
        assertThat(run("reader", "--tcp", "x", "--period", "0").exit()).isEqualTo(ExitCodes.USAGE);
        assertThat(run("reader", "--tcp", "x", "--duration", "soon").exit()).isEqualTo(ExitCodes.USAGE);
        assertThat(run("reader-sim").exit()).isEqualTo(ExitCodes.USAGE);
        assertThat(run("reader-sim", "--tcp", "0", "--tag", "30X").exit()).isEqualTo(ExitCodes.USAGE);
    }

    @Test
    void readerSimServesTcpWithATagsFileAndFaults(@TempDir Path dir) throws Exception {
        Path tags = dir.resolve("tags.txt");
        Files.writeString(tags, "# two boxes\n" + EPC + " 2\n35000000A0000000000004D2 1 0 100000\n");
        int port = freePort();
        CompletableFuture<Run> sim = inThread(() ->
                run("reader-sim", "--tcp", String.valueOf(port), "--tags", tags.toString(), "--drop-every", "4", "--duration", "4s"));
        BriReader reader = BriReader.tcp("127.0.0.1", port, BriReaderConfig.defaults().withAntennas(List.of(1, 2))
                .withReplyTimeout(Duration.ofMillis(300)).withBackoff(Duration.ofMillis(20), Duration.ofMillis(50)));
        awaitListening(port);
        int ok = 0, failed = 0;
        Set<TagRead> seen = Set.of();
        long deadline = System.nanoTime() + Duration.ofMillis(2500).toNanos();
        while (ok < 3 && System.nanoTime() < deadline) {
            try {
                seen = reader.read();
                ok++;
            } catch (ReaderException e) {
                if (reader.status().state() == org.autoid.pose.adapter.reader.ConnectionState.CONNECTED) failed++;
            }
        }
        reader.close();
        assertThat(ok).isEqualTo(3);
        assertThat(failed).as("every fourth reply is dropped").isPositive();
        assertThat(seen).extracting(TagRead::epcHex, TagRead::antenna).containsExactlyInAnyOrder(
                org.assertj.core.groups.Tuple.tuple(EPC, 2), org.assertj.core.groups.Tuple.tuple("35000000A0000000000004D2", 1));
        Run r = sim.get();
        assertThat(r.exit()).isEqualTo(ExitCodes.OK);
        assertThat(r.out()).contains("BRI on 127.0.0.1:" + port, "2 tags");
    }

    @Test
    void readerSimAndReaderOverASocatPty(@TempDir Path dir) throws Exception {
        try (SocatPtyPair pty = new SocatPtyPair(dir)) {
            CompletableFuture<Run> sim = inThread(() ->
                    run("reader-sim", "--pty", pty.deviceEnd(), "--tag", EPC + ":1", "--duration", "6s"));
            Run r = run("reader", "--port", pty.hostEnd(), "--period", "20", "--timeout", "300", "--count", "1", "--duration", "5s"); // generous: CI machines are loaded
            assertThat(r.exit()).as(r.err()).isEqualTo(ExitCodes.OK);
            assertThat(r.out()).contains("\"event\":\"arrival\"", "\"epc\":\"" + EPC + "\"", "\"antenna\":1");
            assertThat(sim.get().exit()).isEqualTo(ExitCodes.OK);
        }
    }
}

package org.autoid.pose.adapter.pml;

import com.sun.net.httpserver.HttpExchange;
import com.sun.net.httpserver.HttpServer;
import org.autoid.pose.core.autoid.ObjectInfo;
import org.autoid.pose.core.autoid.pml.PmlException;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.io.IOException;
import java.io.OutputStream;
import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.net.URI;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.atomic.AtomicInteger;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

/** PmlClient against a real HTTP server on loopback. */
class PmlClientHttpTest {
    static HttpServer server;
    static ExecutorService pool;
    static String base;
    static final AtomicInteger fileHits = new AtomicInteger();
    static final PmlClient client = new PmlClient(Duration.ofSeconds(2), Duration.ofMillis(1500), 64 * 1024, 3); // below the slow server's 2.5 s, above a loaded CI machine's stalls

    @BeforeAll
    static void start() throws IOException {
        server = HttpServer.create(new InetSocketAddress(InetAddress.getLoopbackAddress(), 0), 0);
        pool = Executors.newCachedThreadPool();
        server.setExecutor(pool);
        String good = Files.readString(Path.of("samples/box.pml"));
        server.createContext("/good.pml", x -> send(x, 200, good));
        server.createContext("/core.pml", x -> send(x, 200, Files.readString(Path.of("samples/box-pmlcore.xml"))));
        server.createContext("/broken.pml", x -> send(x, 200, "<PML><MSR LABEL=\"Length\" M=\"1\">0.1</MSR>"));
        server.createContext("/units.pml", x -> send(x, 200, good.replace("LABEL=\"Width\" M=\"1\"", "LABEL=\"Width\" KG=\"1\"")));
        server.createContext("/noheight.pml", x -> send(x, 200, good.replace("<MSR LABEL=\"Height\" M=\"1\">0.05</MSR>", "")));
        server.createContext("/slow.pml", x -> {
            try {
                Thread.sleep(2500);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            }
            send(x, 200, good);
        });
        server.createContext("/huge.pml", x -> { // chunked, no Content-Length: the cap must cut the stream
            x.sendResponseHeaders(200, 0);
            byte[] chunk = ("<!-- " + "x".repeat(1000) + " -->\n").getBytes(StandardCharsets.UTF_8);
            try (OutputStream o = x.getResponseBody()) {
                o.write("<PML>".getBytes(StandardCharsets.UTF_8));
                for (int i = 0; i < 4000; i++) o.write(chunk);
            } catch (IOException clientHungUp) {
                // expected: the client cancels at the cap
            }
        });
        server.createContext("/huge-declared.pml", x -> {
            byte[] body = good.repeat(200).getBytes(StandardCharsets.UTF_8);
            x.sendResponseHeaders(200, body.length);
            try (OutputStream o = x.getResponseBody()) {
                o.write(body);
            } catch (IOException clientHungUp) {
                // expected
            }
        });
        server.createContext("/to-file", x -> redirect(x, Path.of("samples/box.pml").toAbsolutePath().toUri().toString()));
        server.createContext("/to-good", x -> redirect(x, "/good.pml"));
        server.createContext("/loop", x -> redirect(x, "/loop"));
        server.createContext("/missing.pml", x -> send(x, 404, "not here"));
        server.start();
        base = "http://127.0.0.1:" + server.getAddress().getPort();
    }

    @AfterAll
    static void stop() {
        server.stop(0);
        pool.shutdownNow();
    }

    static void send(HttpExchange x, int status, String body) throws IOException {
        byte[] b = body.getBytes(StandardCharsets.UTF_8);
        x.getResponseHeaders().set("Content-Type", "application/xml");
        x.sendResponseHeaders(status, b.length);
        try (OutputStream o = x.getResponseBody()) {
            o.write(b);
        }
    }

    static void redirect(HttpExchange x, String location) throws IOException {
        x.getResponseHeaders().set("Location", location);
        x.sendResponseHeaders(302, -1);
        x.close();
    }

    @Test
    void goodPaperAndCoreDocuments() {
        ObjectInfo o = client.load(URI.create(base + "/good.pml"));
        assertThat(o.dimensions().length()).isEqualTo(0.10);
        assertThat(o.dimensions().width()).isEqualTo(0.05);
        assertThat(o.dimensions().height()).isEqualTo(0.05);
        assertThat(o.dimensions().module()).isEqualTo(0.005);
        assertThat(client.load(URI.create(base + "/core.pml"))).isEqualTo(o);
    }

    @Test
    void brokenDocumentsNameTheUrl() {
        assertThatThrownBy(() -> client.load(URI.create(base + "/broken.pml"))).isInstanceOf(PmlSyntaxException.class)
                .hasMessageContaining(base + "/broken.pml").hasMessageContaining("malformed XML");
        assertThatThrownBy(() -> client.load(URI.create(base + "/units.pml"))).isInstanceOf(PmlException.class)
                .hasMessageContaining(base + "/units.pml").hasMessageContaining("Width is not a length");
        assertThatThrownBy(() -> client.load(URI.create(base + "/noheight.pml")))
                .hasMessageContaining(base + "/noheight.pml").hasMessageContaining("missing measurement Height");
        assertThatThrownBy(() -> client.load(URI.create(base + "/missing.pml"))).isInstanceOf(PmlFetchException.class)
                .hasMessageContaining("HTTP status 404");
    }

    @Test
    void slowServerTimesOut() {
        long t0 = System.nanoTime();
        assertThatThrownBy(() -> client.load(URI.create(base + "/slow.pml"))).isInstanceOf(PmlFetchException.class)
                .hasMessageContaining("timed out").hasMessageContaining("/slow.pml");
        assertThat((System.nanoTime() - t0) / 1e6).isLessThan(2000);
    }

    @Test
    void hugeAnswersAreCut() {
        assertThatThrownBy(() -> client.load(URI.create(base + "/huge.pml"))).isInstanceOf(PmlTooLargeException.class)
                .hasMessageContaining("65536 bytes").hasMessageContaining("/huge.pml");
        assertThatThrownBy(() -> client.load(URI.create(base + "/huge-declared.pml"))).isInstanceOf(PmlTooLargeException.class);
    }

    @Test
    void redirectToFileIsRefusedButHttpRedirectsAreFollowed() {
        assertThatThrownBy(() -> client.load(URI.create(base + "/to-file"))).isInstanceOf(PmlFetchException.class)
                .hasMessageContaining("refused").hasMessageContaining("file:");
        assertThat(client.load(URI.create(base + "/to-good")).dimensions().length()).isEqualTo(0.10);
        assertThatThrownBy(() -> client.load(URI.create(base + "/loop"))).hasMessageContaining("more than 3 redirects");
    }

    @Test
    void fileAndClasspathUrls(@TempDir Path dir) throws IOException {
        assertThat(client.load(URI.create("classpath:/autoid/box.pml")).dimensions().module()).isEqualTo(0.005);
        assertThat(client.load(Path.of("samples/box.pml").toAbsolutePath().toUri()).dimensions().height()).isEqualTo(0.05);
        Path big = dir.resolve("big.pml");
        Files.writeString(big, "<PML>" + " ".repeat(70 * 1024) + "</PML>");
        assertThatThrownBy(() -> client.load(big.toUri())).isInstanceOf(PmlTooLargeException.class);
        assertThatThrownBy(() -> client.load(URI.create("classpath:/autoid/nope.pml"))).hasMessageContaining("no such resource");
        assertThatThrownBy(() -> client.load(URI.create("ftp://127.0.0.1/x.pml"))).hasMessageContaining("unsupported URL scheme");
        assertThatThrownBy(() -> PmlFiles.load(dir.resolve("absent.pml"))).isInstanceOf(PmlFetchException.class)
                .hasMessageContaining("absent.pml").hasMessageContaining("no such file");
    }
}

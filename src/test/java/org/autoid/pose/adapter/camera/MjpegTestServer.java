package org.autoid.pose.adapter.camera;

import com.sun.net.httpserver.HttpExchange;
import com.sun.net.httpserver.HttpServer;

import java.io.IOException;
import java.io.OutputStream;
import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.net.URI;
import java.nio.charset.StandardCharsets;
import java.util.List;
import java.util.Set;
import java.util.concurrent.ConcurrentLinkedQueue;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.atomic.AtomicInteger;

/**
 * A real MJPEG server on 127.0.0.1 (the JDK's HTTP server): each connection streams the given
 * JPEG parts round-robin as multipart/x-mixed-replace. A queued {@link Plan} shapes the next
 * connection: cut it after N parts, send garbage instead of some parts, leave out Content-Length.
 */
public final class MjpegTestServer implements AutoCloseable {
    /** @param cutAfter parts sent before the connection is closed (-1 = never) */
    public record Plan(int cutAfter, Set<Integer> corruptParts, boolean contentLength) {
        public static Plan forever() {
            return new Plan(-1, Set.of(), true);
        }
    }

    private final HttpServer server;
    private final ExecutorService pool = Executors.newCachedThreadPool(r -> {
        Thread t = new Thread(r, "mjpeg-test-server");
        t.setDaemon(true);
        return t;
    });
    private final List<byte[]> parts;
    private final ConcurrentLinkedQueue<Plan> plans = new ConcurrentLinkedQueue<>();
    private final AtomicInteger connections = new AtomicInteger();
    private final AtomicInteger sent = new AtomicInteger();
    private final long periodMs;
    private volatile boolean closed;

    public MjpegTestServer(List<byte[]> jpegParts, long periodMs) throws IOException {
        this.parts = List.copyOf(jpegParts);
        this.periodMs = periodMs;
        server = HttpServer.create(new InetSocketAddress(InetAddress.getLoopbackAddress(), 0), 0);
        server.setExecutor(pool);
        server.createContext("/stream", this::stream);
        server.createContext("/notmjpeg", x -> {
            byte[] b = "hello".getBytes(StandardCharsets.US_ASCII);
            x.getResponseHeaders().set("Content-Type", "text/plain");
            x.sendResponseHeaders(200, b.length);
            try (OutputStream o = x.getResponseBody()) {
                o.write(b);
            }
        });
        server.start();
    }

    public URI uri() {
        return URI.create("http://127.0.0.1:" + server.getAddress().getPort() + "/stream");
    }

    public URI uri(String path) {
        return URI.create("http://127.0.0.1:" + server.getAddress().getPort() + path);
    }

    public void queue(Plan p) {
        plans.add(p);
    }

    public int connections() {
        return connections.get();
    }

    public int partsSent() {
        return sent.get();
    }

    private void stream(HttpExchange x) throws IOException {
        connections.incrementAndGet();
        Plan plan = plans.poll();
        if (plan == null) plan = Plan.forever();
        x.getResponseHeaders().set("Content-Type", "multipart/x-mixed-replace; boundary=\"frameboundary\"");
        x.sendResponseHeaders(200, 0);
        try (OutputStream o = x.getResponseBody()) {
            for (int i = 0; !closed && (plan.cutAfter() < 0 || i < plan.cutAfter()); i++) {
                byte[] body = plan.corruptParts().contains(i) ? "this is not a JPEG at all".getBytes(StandardCharsets.US_ASCII)
                        : parts.get(i % parts.size());
                StringBuilder h = new StringBuilder("--frameboundary\r\nContent-Type: image/jpeg\r\n");
                if (plan.contentLength()) h.append("Content-Length: ").append(body.length).append("\r\n");
                h.append("\r\n");
                o.write(h.toString().getBytes(StandardCharsets.US_ASCII));
                o.write(body);
                o.write("\r\n".getBytes(StandardCharsets.US_ASCII));
                o.flush();
                sent.incrementAndGet();
                try {
                    Thread.sleep(periodMs);
                } catch (InterruptedException e) {
                    return;
                }
            }
        } catch (IOException e) {
            // the client went away
        }
    }

    @Override
    public void close() {
        closed = true;
        server.stop(0);
        pool.shutdownNow();
    }
}

package org.autoid.pose.adapter.pml;

import org.autoid.pose.core.autoid.ObjectInfo;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

import java.io.IOException;
import java.io.InputStream;
import java.net.URI;
import java.net.URL;
import java.net.http.HttpClient;
import java.net.http.HttpRequest;
import java.net.http.HttpResponse;
import java.net.http.HttpTimeoutException;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.time.Duration;
import java.util.Locale;
import java.util.Objects;
import java.util.Set;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.TimeoutException;

/**
 * Fetches a PML document by URL and reads it: {@code http}/{@code https} through
 * {@link HttpClient}, {@code file}, {@code classpath:/path} (a resource) and {@code jar:}.
 * Every read is capped at {@code maxBytes}. HTTP redirects are followed here, not by the client
 * ({@code Redirect.NEVER}), and only from http(s) to http(s), at most {@code maxRedirects} times:
 * a PML server must not be able to make the station read a local file.
 */
public final class PmlClient {
    private static final Logger LOG = LoggerFactory.getLogger(PmlClient.class);
    public static final long DEFAULT_MAX_BYTES = 1L << 20;
    public static final Duration DEFAULT_CONNECT_TIMEOUT = Duration.ofSeconds(5);
    public static final Duration DEFAULT_REQUEST_TIMEOUT = Duration.ofSeconds(10);
    public static final int DEFAULT_MAX_REDIRECTS = 5;
    private static final Set<Integer> REDIRECTS = Set.of(301, 302, 303, 307, 308);

    private final Duration requestTimeout;
    private final long maxBytes;
    private final int maxRedirects;
    private final Duration connectTimeout;
    private volatile HttpClient http;

    public PmlClient() {
        this(DEFAULT_CONNECT_TIMEOUT, DEFAULT_REQUEST_TIMEOUT, DEFAULT_MAX_BYTES, DEFAULT_MAX_REDIRECTS);
    }

    public PmlClient(Duration connectTimeout, Duration requestTimeout, long maxBytes, int maxRedirects) {
        this.requestTimeout = Objects.requireNonNull(requestTimeout);
        this.maxBytes = maxBytes;
        this.maxRedirects = maxRedirects;
        this.connectTimeout = Objects.requireNonNull(connectTimeout);
    }

    /** Fetches and parses; the result carries the PML's own ID as EPC, if it has one. */
    public ObjectInfo load(URI uri) {
        return PmlParser.parse(fetch(uri), uri.toString());
    }

    /** For the station: the same as {@link #load(URI)} off the caller's thread. */
    public CompletableFuture<ObjectInfo> loadAsync(URI uri) {
        return CompletableFuture.supplyAsync(() -> load(uri));
    }

    /** The raw bytes, at most {@code maxBytes}. */
    public byte[] fetch(URI uri) {
        String scheme = uri.getScheme() == null ? "" : uri.getScheme().toLowerCase(Locale.ROOT);
        return switch (scheme) {
            case "http", "https" -> fetchHttp(uri);
            case "file" -> readFile(Path.of(uri), uri.toString(), maxBytes);
            case "classpath" -> readResource(uri);
            case "jar" -> readUrl(uri);
            default -> throw new PmlFetchException(uri.toString(), "unsupported URL scheme '" + scheme
                    + "' (http, https, file, classpath, jar)");
        };
    }

    // Created on first HTTP use: file and classpath reads need no selector thread.
    private HttpClient http() {
        HttpClient h = http;
        if (h == null) {
            synchronized (this) {
                if (http == null) {
                    http = HttpClient.newBuilder().connectTimeout(connectTimeout)
                            .followRedirects(HttpClient.Redirect.NEVER).build();
                }
                h = http;
            }
        }
        return h;
    }

    private byte[] fetchHttp(URI first) {
        URI current = first;
        for (int hop = 0; ; hop++) {
            HttpResponse<byte[]> r = send(current);
            int status = r.statusCode();
            if (status >= 200 && status < 300) return r.body();
            if (!REDIRECTS.contains(status)) throw new PmlFetchException(current.toString(), "HTTP status " + status);
            String location = r.headers().firstValue("Location").orElseThrow(() ->
                    new PmlFetchException(first.toString(), "HTTP " + status + " redirect without a Location"));
            URI next;
            try {
                next = current.resolve(location.trim());
            } catch (IllegalArgumentException e) {
                throw new PmlFetchException(first.toString(), "HTTP " + status + " redirect to a malformed Location: " + location, e);
            }
            String s = next.getScheme() == null ? "" : next.getScheme().toLowerCase(Locale.ROOT);
            if (!s.equals("http") && !s.equals("https")) {
                throw new PmlFetchException(first.toString(), "redirect to " + next
                        + " refused: only http(s) to http(s) redirects are followed");
            }
            if (hop + 1 > maxRedirects) throw new PmlFetchException(first.toString(), "more than " + maxRedirects + " redirects");
            LOG.debug("PML {} redirected to {}", current, next);
            current = next;
        }
    }

    private HttpResponse<byte[]> send(URI uri) {
        String source = uri.toString();
        HttpRequest req = HttpRequest.newBuilder(uri).timeout(requestTimeout)
                .header("Accept", "application/xml, text/xml, */*").GET().build();
        CompletableFuture<HttpResponse<byte[]>> f = http().sendAsync(req, info ->
                new CappedBodySubscriber(maxBytes, info.headers().firstValueAsLong("Content-Length").orElse(-1), source));
        try {
            // The request timeout covers the headers only; this bounds the body too.
            return f.get(requestTimeout.toMillis() * 2, TimeUnit.MILLISECONDS);
        } catch (TimeoutException e) {
            f.cancel(true);
            throw new PmlFetchException(source, "timed out after " + requestTimeout.toMillis() * 2 + " ms reading the answer", e);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new PmlFetchException(source, "interrupted", e);
        } catch (ExecutionException e) {
            Throwable c = e.getCause();
            if (c instanceof PmlFetchException p) throw p;
            if (c instanceof IOException && c.getCause() instanceof PmlFetchException p) throw p;
            if (c instanceof HttpTimeoutException) {
                throw new PmlFetchException(source, "timed out after " + requestTimeout.toMillis() + " ms (" + c.getMessage() + ")", c);
            }
            if (c instanceof java.net.ConnectException) {
                throw new PmlFetchException(source, "cannot connect to " + uri.getHost() + ":" + uri.getPort() + " (" + c + ")", c);
            }
            throw new PmlFetchException(source, "HTTP request failed: " + c, c);
        }
    }

    static byte[] readFile(Path path, String source, long maxBytes) {
        try (InputStream in = Files.newInputStream(path)) {
            return readCapped(in, source, maxBytes);
        } catch (NoSuchFileException e) {
            throw new PmlFetchException(source, "no such file", e);
        } catch (IOException e) {
            throw new PmlFetchException(source, "cannot read: " + e.getMessage(), e);
        }
    }

    private byte[] readResource(URI uri) {
        String path = uri.getPath() != null ? uri.getPath() : uri.getSchemeSpecificPart();
        String name = path.startsWith("/") ? path.substring(1) : path;
        InputStream in = PmlClient.class.getClassLoader().getResourceAsStream(name);
        if (in == null) throw new PmlFetchException(uri.toString(), "no such resource on the classpath");
        try (in) {
            return readCapped(in, uri.toString(), maxBytes);
        } catch (IOException e) {
            throw new PmlFetchException(uri.toString(), "cannot read: " + e.getMessage(), e);
        }
    }

    private byte[] readUrl(URI uri) {
        try {
            URL url = uri.toURL();
            try (InputStream in = url.openStream()) {
                return readCapped(in, uri.toString(), maxBytes);
            }
        } catch (IOException e) {
            throw new PmlFetchException(uri.toString(), "cannot read: " + e.getMessage(), e);
        }
    }

    private static byte[] readCapped(InputStream in, String source, long maxBytes) throws IOException {
        byte[] data = in.readNBytes((int) Math.min(Integer.MAX_VALUE - 8, maxBytes + 1));
        if (data.length > maxBytes) throw new PmlTooLargeException(source, maxBytes);
        return data;
    }
}

package org.autoid.pose.adapter.camera;

import org.autoid.pose.adapter.image.Jpeg;
import org.autoid.pose.core.vision.image.RgbU8;

import javax.net.ssl.SSLContext;
import java.io.EOFException;
import java.io.FilterInputStream;
import java.io.IOException;
import java.io.InputStream;
import java.net.ConnectException;
import java.net.URI;
import java.net.http.HttpClient;
import java.net.http.HttpConnectTimeoutException;
import java.net.http.HttpRequest;
import java.net.http.HttpResponse;
import java.net.http.HttpTimeoutException;
import java.security.NoSuchAlgorithmException;
import java.time.Duration;
import java.time.Instant;
import java.util.List;
import java.util.Locale;
import java.util.Objects;
import java.util.concurrent.CancellationException;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.Executors;
import java.util.concurrent.ScheduledExecutorService;
import java.util.concurrent.ScheduledFuture;
import java.util.concurrent.TimeUnit;

/**
 * An MJPEG camera over HTTP(S): a multipart body whose parts are JPEG images (what IP cameras,
 * {@code mjpg-streamer}, {@code ffmpeg -f mpjpeg} and phone camera apps serve), read leniently by
 * {@link MultipartReader} whatever the Content-Type says. The HTTP is the JDK's {@link HttpClient}
 * (HTTP/1.1, TLS with the JVM's trust store or a given {@link SSLContext}, chunked bodies); redirects and
 * authentication are handled here because the client's own can do neither Digest nor tell whether an
 * answer was refused: up to 5 redirects are followed (never from https to http); a 401 is answered once
 * with Digest or Basic ({@link HttpAuthChallenge}) from {@link CameraCredentials}, which are never logged.
 *
 * <p>Failures are classified: a part that does not decode is {@link FrameSourceException.Kind#CORRUPT_FRAME}
 * and the stream goes on; an ended, cut or silent stream (no byte for {@code readTimeout}), a refused
 * connection or an HTTP error is {@link FrameSourceException.Kind#LOST} and the next grab reconnects after
 * a back-off that doubles from {@code backoffInitial} to {@code backoffMax}; a refused password (a second
 * 401), no credentials for a camera that wants them, a 403 or a redirect to plain http is
 * {@link FrameSourceException.Kind#UNAVAILABLE}: one clear error, no retries. {@link #close()} ends a
 * blocked grab at once (it closes the body stream, which wakes the reading thread, or cancels the request).
 * A frame's {@code captureNanos} is when its last byte arrived; {@code captureMs} is the JPEG decode.
 */
public final class MjpegFrameSource implements FrameSource {
    public static final Duration DEFAULT_CONNECT_TIMEOUT = Duration.ofSeconds(3);
    public static final Duration DEFAULT_READ_TIMEOUT = Duration.ofSeconds(3);
    static final int MAX_REDIRECTS = 5;

    /** Closes bodies that went silent; one daemon thread for all sources. */
    private static final ScheduledExecutorService WATCHDOG = Executors.newSingleThreadScheduledExecutor(r -> {
        Thread t = new Thread(r, "mjpeg-watchdog");
        t.setDaemon(true);
        return t;
    });

    private final URI uri; // without user-info
    private final CameraCredentials credentials;
    private final Duration connectTimeout, readTimeout, backoffInitial, backoffMax;
    private final HttpClient client;
    private volatile CompletableFuture<HttpResponse<InputStream>> pending;
    private volatile Body body;
    private MultipartReader reader;
    private String contentType;
    private int partsThisConnection;
    private long seq;
    private Duration backoff = Duration.ZERO;
    private long retryAtNanos;
    private volatile boolean closed;

    /** Credentials from the URL's user-info or the environment; the JVM's trust store; 3 s timeouts. */
    public MjpegFrameSource(URI uri) {
        this(uri, DEFAULT_CONNECT_TIMEOUT, DEFAULT_READ_TIMEOUT, Duration.ofMillis(200), Duration.ofSeconds(5));
    }

    public MjpegFrameSource(URI uri, Duration connectTimeout, Duration readTimeout, Duration backoffInitial, Duration backoffMax) {
        this(uri, CameraCredentials.resolve(uri, null, System.getenv()), null, connectTimeout, readTimeout, backoffInitial, backoffMax);
    }

    /**
     * @param credentials null = none (a camera that asks for a password then fails with a clear error)
     * @param ssl         null = the JVM's default (its trust store)
     */
    public MjpegFrameSource(URI uri, CameraCredentials credentials, SSLContext ssl, Duration connectTimeout, Duration readTimeout,
                            Duration backoffInitial, Duration backoffMax) {
        String s = uri.getScheme() == null ? "" : uri.getScheme().toLowerCase(Locale.ROOT);
        if (!s.equals("http") && !s.equals("https")) throw new IllegalArgumentException("MJPEG URL must be http(s): " + CameraCredentials.withoutUserInfo(uri));
        if (uri.getHost() == null) throw new IllegalArgumentException("no host in MJPEG URL " + CameraCredentials.withoutUserInfo(uri));
        this.uri = CameraCredentials.withoutUserInfo(uri);
        this.credentials = credentials;
        this.connectTimeout = connectTimeout;
        this.readTimeout = readTimeout;
        this.backoffInitial = backoffInitial;
        this.backoffMax = backoffMax;
        try {
            this.client = HttpClient.newBuilder().version(HttpClient.Version.HTTP_1_1).connectTimeout(connectTimeout)
                    .followRedirects(HttpClient.Redirect.NEVER).sslContext(ssl != null ? ssl : SSLContext.getDefault()).build();
        } catch (NoSuchAlgorithmException e) {
            throw new IllegalStateException("no TLS in this JVM", e);
        }
    }

    @Override
    public String describe() {
        return "mjpeg " + uri;
    }

    /** True while a stream is open. */
    public boolean connected() {
        return body != null;
    }

    @Override
    public Frame grab() throws FrameSourceException, InterruptedException {
        if (closed) throw closedException();
        if (body == null) connect();
        byte[] part;
        long arrived;
        Body b = body;
        try {
            part = reader.nextPart();
            arrived = System.nanoTime();
        } catch (IOException e) {
            boolean silent = b.timedOut;
            boolean first = partsThisConnection == 0;
            drop();
            if (closed) throw closedException();
            String why = silent ? "no data for " + readTimeout.toMillis() + " ms"
                    : e instanceof EOFException ? e.getMessage() : String.valueOf(e.getMessage());
            if (first && !silent) why = "not an MJPEG stream (Content-Type " + contentType + "): " + why;
            throw new FrameSourceException(FrameSourceException.Kind.LOST, describe() + ": " + why + "; reconnecting", e);
        }
        partsThisConnection++;
        long s = ++seq;
        RgbU8 img;
        try {
            img = Jpeg.decode(part);
            if (img == null) throw new IOException("not an image");
        } catch (IOException | RuntimeException e) {
            throw new FrameSourceException(FrameSourceException.Kind.CORRUPT_FRAME,
                    describe() + ": part " + s + " (" + part.length + " bytes) is not a JPEG: " + e.getMessage(), e);
        }
        long decoded = System.nanoTime();
        backoff = Duration.ZERO;
        return new Frame(img, s, Instant.now(), arrived, (decoded - arrived) / 1e6);
    }

    private FrameSourceException closedException() {
        return new FrameSourceException(FrameSourceException.Kind.CLOSED, describe() + " is closed");
    }

    private void connect() throws FrameSourceException, InterruptedException {
        long wait = retryAtNanos - System.nanoTime();
        while (wait > 0) {
            if (closed) throw closedException();
            Thread.sleep(Math.min(50, wait / 1_000_000 + 1));
            wait = retryAtNanos - System.nanoTime();
        }
        try {
            HttpResponse<InputStream> r = open();
            contentType = r.headers().firstValue("Content-Type").orElse("none");
            Body b = new Body(r.body());
            body = b;
            if (closed) b.closeQuietly();
            reader = new MultipartReader(b, MultipartReader.boundaryOf(contentType));
            partsThisConnection = 0;
            long period = Math.max(50, readTimeout.toMillis() / 4);
            b.watch = WATCHDOG.scheduleAtFixedRate(b::checkSilence, period, period, TimeUnit.MILLISECONDS);
        } catch (IOException | RuntimeException e) {
            body = null;
            backoff = backoff.isZero() ? backoffInitial : min(backoff.multipliedBy(2), backoffMax);
            retryAtNanos = System.nanoTime() + backoff.toNanos();
            if (closed) throw closedException();
            throw new FrameSourceException(FrameSourceException.Kind.LOST, describe() + ": cannot connect: " + message(e)
                    + "; retrying in " + backoff.toMillis() + " ms", e);
        }
    }

    /** GET with redirects and one answer per authentication challenge; the 2xx response or an exception. */
    private HttpResponse<InputStream> open() throws IOException, FrameSourceException, InterruptedException {
        URI target = uri;
        for (int hop = 0; hop <= MAX_REDIRECTS; hop++) {
            String authorization = null;
            while (true) {
                HttpRequest.Builder rb = HttpRequest.newBuilder(target).GET().timeout(readTimeout.plus(connectTimeout))
                        .header("Accept", "multipart/x-mixed-replace, image/jpeg, */*").header("User-Agent", "pose-station");
                if (authorization != null) rb.header("Authorization", authorization);
                HttpResponse<InputStream> r = send(rb.build());
                int code = r.statusCode();
                if (code >= 200 && code < 300) return r;
                closeQuietly(r.body());
                if (code == 401) {
                    List<HttpAuthChallenge> cs = HttpAuthChallenge.parse(r.headers().allValues("WWW-Authenticate"));
                    String realm = cs.isEmpty() ? "" : " (realm \"" + cs.get(0).params().getOrDefault("realm", "") + "\")";
                    if (credentials == null)
                        throw unavailable("HTTP 401: the camera asks for a user name and password" + realm
                                + "; give them in the URL (http://user:password@host/...), a credentials file (chmod 600) or "
                                + CameraCredentials.ENV_USER + " / " + CameraCredentials.ENV_PASSWORD);
                    if (authorization != null)
                        throw unavailable("HTTP 401: the camera refused " + credentials + realm + ": wrong user name or password");
                    HttpAuthChallenge c = HttpAuthChallenge.best(cs);
                    if (c == null)
                        throw unavailable("HTTP 401: the camera asks for authentication " + r.headers().allValues("WWW-Authenticate")
                                + ", and only Basic and Digest are supported");
                    String t = target.getRawPath() == null || target.getRawPath().isEmpty() ? "/" : target.getRawPath();
                    if (target.getRawQuery() != null) t += "?" + target.getRawQuery();
                    authorization = c.authorization(credentials, "GET", t);
                    continue;
                }
                if (code == 403) throw unavailable("HTTP 403: the camera forbids this stream" + (credentials == null ? "" : " to " + credentials));
                if (code >= 300 && code < 400 && r.headers().firstValue("Location").isPresent()) {
                    URI next = target.resolve(r.headers().firstValue("Location").get());
                    if ("https".equalsIgnoreCase(target.getScheme()) && !"https".equalsIgnoreCase(next.getScheme()))
                        throw unavailable("HTTP " + code + ": redirected from https to " + CameraCredentials.withoutUserInfo(next)
                                + ", refused (it would send the stream and any password in clear)");
                    target = CameraCredentials.withoutUserInfo(next);
                    break;
                }
                throw new IOException("HTTP status " + code + (target.equals(uri) ? "" : " from " + target));
            }
        }
        throw new IOException("more than " + MAX_REDIRECTS + " redirects");
    }

    private FrameSourceException unavailable(String why) {
        return new FrameSourceException(FrameSourceException.Kind.UNAVAILABLE, describe() + ": " + why);
    }

    /** Sends and waits; {@link #close()} cancels the wait. */
    private HttpResponse<InputStream> send(HttpRequest req) throws IOException, InterruptedException {
        CompletableFuture<HttpResponse<InputStream>> f = client.sendAsync(req, HttpResponse.BodyHandlers.ofInputStream());
        pending = f;
        try {
            if (closed) f.cancel(true);
            return f.get();
        } catch (CancellationException e) {
            throw new IOException("closed");
        } catch (ExecutionException e) {
            Throwable c = e.getCause();
            if (c instanceof IOException io) throw io;
            throw new IOException(c);
        } finally {
            pending = null;
        }
    }

    private static String message(Throwable e) {
        if (e instanceof HttpConnectTimeoutException) return "no connection within the connect timeout";
        if (e instanceof HttpTimeoutException) return "no response within the timeout";
        if (e instanceof ConnectException) return "connection refused";
        Throwable root = e;
        while (root.getMessage() == null && root.getCause() != null) root = root.getCause();
        if (root instanceof ConnectException) return "connection refused";
        return root.getMessage() != null ? root.getMessage() : root.getClass().getSimpleName();
    }

    private static Duration min(Duration a, Duration b) {
        return a.compareTo(b) <= 0 ? a : b;
    }

    /** The boundary parameter of a multipart content type, or null. */
    static String boundaryOf(String contentType) {
        return MultipartReader.boundaryOf(contentType);
    }

    private void drop() {
        Body b = body;
        body = null;
        reader = null;
        if (b != null) b.closeQuietly();
        if (backoff.isZero()) backoff = backoffInitial;
        retryAtNanos = System.nanoTime() + Math.min(backoff.toNanos(), backoffInitial.toNanos());
    }

    @Override
    public void close() {
        closed = true;
        CompletableFuture<?> f = pending;
        if (f != null) f.cancel(true);
        Body b = body;
        if (b != null) b.closeQuietly(); // a grab blocked in a read fails at once
    }

    private static void closeQuietly(InputStream in) {
        try {
            in.close();
        } catch (IOException ignored) {
            // gone already
        }
    }

    /**
     * The response body, watched: the JDK client's timeouts end at the response headers, so a stream that
     * goes silent mid-body is closed here when a read has waited {@code readTimeout} for a byte.
     */
    private final class Body extends FilterInputStream {
        volatile long waitingSince; // 0 = not inside a read
        volatile boolean timedOut;
        volatile ScheduledFuture<?> watch;

        Body(InputStream in) {
            super(Objects.requireNonNull(in));
        }

        @Override
        public int read(byte[] b, int off, int len) throws IOException {
            waitingSince = System.nanoTime();
            try {
                return super.read(b, off, len);
            } finally {
                waitingSince = 0;
            }
        }

        @Override
        public int read() throws IOException {
            byte[] one = new byte[1];
            int n = read(one, 0, 1);
            return n < 0 ? -1 : one[0] & 0xFF;
        }

        void checkSilence() {
            long w = waitingSince;
            if (w != 0 && System.nanoTime() - w > readTimeout.toNanos()) {
                timedOut = true;
                closeQuietly();
            }
        }

        void closeQuietly() {
            ScheduledFuture<?> s = watch;
            if (s != null) s.cancel(false);
            MjpegFrameSource.closeQuietly(in);
        }
    }
}

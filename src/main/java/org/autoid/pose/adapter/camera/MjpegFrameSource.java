package org.autoid.pose.adapter.camera;

import org.autoid.pose.adapter.image.Jpeg;
import org.autoid.pose.core.vision.image.RgbU8;

import java.io.BufferedInputStream;
import java.io.ByteArrayOutputStream;
import java.io.EOFException;
import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.net.InetSocketAddress;
import java.net.Socket;
import java.net.SocketTimeoutException;
import java.net.URI;
import java.nio.charset.StandardCharsets;
import java.time.Duration;
import java.time.Instant;
import java.util.Locale;

/**
 * An MJPEG camera over HTTP: a {@code multipart/x-mixed-replace} response whose parts are JPEG
 * images (what IP cameras, {@code mjpg-streamer}, {@code ffmpeg -f mpjpeg} and most phone camera
 * apps serve). A direct HTTP/1.1 reader (plain or chunked bodies) rather than webcam-capture's ipcam
 * driver, and over a plain socket rather than {@code HttpURLConnection} (whose {@code disconnect()}
 * does not unblock a reading thread): it needs no driver registry, has real connect/read timeouts,
 * {@link #close()} ends a blocked grab at once, and each failure is
 * classified — a part that does not decode is {@link FrameSourceException.Kind#CORRUPT_FRAME}
 * and the stream goes on; an ended, cut or silent stream is {@link FrameSourceException.Kind#LOST}
 * and the next grab reconnects, after a back-off that doubles from {@code backoffInitial} to
 * {@code backoffMax} while attempts fail. Parts with a {@code Content-Length} are read exactly;
 * parts without one are read up to the next boundary. No pacing: the server sets the rate.
 */
public final class MjpegFrameSource implements FrameSource {
    public static final Duration DEFAULT_CONNECT_TIMEOUT = Duration.ofSeconds(3);
    public static final Duration DEFAULT_READ_TIMEOUT = Duration.ofSeconds(3);
    private static final int MAX_LINE = 8192;
    private static final int MAX_PART = 32 << 20;

    private final URI uri;
    private final Duration connectTimeout, readTimeout, backoffInitial, backoffMax;
    private volatile Socket connection;
    private InputStream in;
    private byte[] boundary; // "--" + boundary
    private boolean boundaryConsumed;
    private long seq;
    private Duration backoff = Duration.ZERO;
    private long retryAtNanos;
    private volatile boolean closed;

    public MjpegFrameSource(URI uri) {
        this(uri, DEFAULT_CONNECT_TIMEOUT, DEFAULT_READ_TIMEOUT, Duration.ofMillis(200), Duration.ofSeconds(5));
    }

    public MjpegFrameSource(URI uri, Duration connectTimeout, Duration readTimeout, Duration backoffInitial, Duration backoffMax) {
        String s = uri.getScheme() == null ? "" : uri.getScheme().toLowerCase(Locale.ROOT);
        if (!s.equals("http") && !s.equals("https")) throw new IllegalArgumentException("MJPEG URL must be http(s): " + uri);
        this.uri = uri;
        this.connectTimeout = connectTimeout;
        this.readTimeout = readTimeout;
        this.backoffInitial = backoffInitial;
        this.backoffMax = backoffMax;
    }

    @Override
    public String describe() {
        return "mjpeg " + uri;
    }

    /** True while a stream is open. */
    public boolean connected() {
        return in != null;
    }

    @Override
    public Frame grab() throws FrameSourceException, InterruptedException {
        if (closed) throw new FrameSourceException(FrameSourceException.Kind.CLOSED, describe() + " is closed");
        if (in == null) connect();
        byte[] body;
        long t0;
        try {
            body = readPart();
            t0 = System.nanoTime();
        } catch (IOException e) {
            drop();
            if (closed) throw new FrameSourceException(FrameSourceException.Kind.CLOSED, describe() + " is closed");
            String why = e instanceof SocketTimeoutException ? "no data for " + readTimeout.toMillis() + " ms"
                    : e instanceof EOFException ? "stream ended" : e.getMessage();
            throw new FrameSourceException(FrameSourceException.Kind.LOST, describe() + ": " + why + "; reconnecting", e);
        }
        long s = ++seq;
        RgbU8 img;
        try {
            img = Jpeg.decode(body);
            if (img == null) throw new IOException("not an image");
        } catch (IOException | RuntimeException e) {
            throw new FrameSourceException(FrameSourceException.Kind.CORRUPT_FRAME,
                    describe() + ": part " + s + " (" + body.length + " bytes) is not a JPEG: " + e.getMessage(), e);
        }
        long t1 = System.nanoTime();
        backoff = Duration.ZERO;
        return new Frame(img, s, Instant.now(), t1, (t1 - t0) / 1e6);
    }

    private void connect() throws FrameSourceException, InterruptedException {
        long wait = retryAtNanos - System.nanoTime();
        while (wait > 0) {
            if (closed) throw new FrameSourceException(FrameSourceException.Kind.CLOSED, describe() + " is closed");
            Thread.sleep(Math.min(50, wait / 1_000_000 + 1));
            wait = retryAtNanos - System.nanoTime();
        }
        Socket c = null;
        try {
            boolean tls = uri.getScheme().equalsIgnoreCase("https");
            String host = uri.getHost();
            if (host == null) throw new IOException("no host in " + uri);
            int port = uri.getPort() > 0 ? uri.getPort() : tls ? 443 : 80;
            c = tls ? javax.net.ssl.SSLSocketFactory.getDefault().createSocket() : new Socket();
            connection = c;
            if (closed) throw new IOException("closed");
            c.connect(new InetSocketAddress(host, port), (int) connectTimeout.toMillis());
            c.setSoTimeout((int) readTimeout.toMillis());
            String path = uri.getRawPath() == null || uri.getRawPath().isEmpty() ? "/" : uri.getRawPath();
            if (uri.getRawQuery() != null) path += "?" + uri.getRawQuery();
            OutputStream o = c.getOutputStream();
            o.write(("GET " + path + " HTTP/1.1\r\nHost: " + host + (uri.getPort() > 0 ? ":" + port : "")
                    + "\r\nAccept: multipart/x-mixed-replace, */*\r\nUser-Agent: pose-station\r\nConnection: close\r\n\r\n")
                    .getBytes(StandardCharsets.ISO_8859_1));
            o.flush();
            in = new BufferedInputStream(c.getInputStream(), 1 << 16);
            String status = readLine();
            String[] st = status.split(" ", 3);
            if (st.length < 2 || !st[0].startsWith("HTTP/")) throw new IOException("not an HTTP response: " + status);
            String type = null;
            boolean chunked = false;
            for (String h = readLine(); !h.isEmpty(); h = readLine()) {
                int colon = h.indexOf(':');
                if (colon <= 0) continue;
                String name = h.substring(0, colon).trim(), value = h.substring(colon + 1).trim();
                if (name.equalsIgnoreCase("Content-Type")) type = value;
                if (name.equalsIgnoreCase("Transfer-Encoding") && value.toLowerCase(Locale.ROOT).contains("chunked")) chunked = true;
            }
            if (!st[1].equals("200")) throw new IOException("HTTP status " + st[1]);
            String b = boundaryOf(type);
            if (b == null) throw new IOException("not an MJPEG stream (Content-Type " + type + ")");
            boundary = ("--" + (b.startsWith("--") ? b.substring(2) : b)).getBytes(StandardCharsets.ISO_8859_1);
            boundaryConsumed = false;
            if (chunked) in = new BufferedInputStream(new ChunkedInputStream(in), 1 << 16);
        } catch (IOException | RuntimeException e) {
            closeQuietly(c);
            connection = null;
            in = null;
            backoff = backoff.isZero() ? backoffInitial : min(backoff.multipliedBy(2), backoffMax);
            retryAtNanos = System.nanoTime() + backoff.toNanos();
            if (closed) throw new FrameSourceException(FrameSourceException.Kind.CLOSED, describe() + " is closed");
            throw new FrameSourceException(FrameSourceException.Kind.LOST, describe() + ": cannot connect: " + e.getMessage()
                    + "; retrying in " + backoff.toMillis() + " ms", e);
        }
    }

    private static Duration min(Duration a, Duration b) {
        return a.compareTo(b) <= 0 ? a : b;
    }

    /** The boundary parameter of a multipart/x-mixed-replace (or any multipart) content type, or null. */
    static String boundaryOf(String contentType) {
        if (contentType == null || !contentType.toLowerCase(Locale.ROOT).startsWith("multipart/")) return null;
        for (String p : contentType.split(";")) {
            String t = p.trim();
            if (t.toLowerCase(Locale.ROOT).startsWith("boundary=")) {
                String v = t.substring(9).trim();
                if (v.length() >= 2 && v.startsWith("\"") && v.endsWith("\"")) v = v.substring(1, v.length() - 1);
                return v.isEmpty() ? null : v;
            }
        }
        return null;
    }

    private byte[] readPart() throws IOException {
        if (!boundaryConsumed) {
            // Skip the preamble / the CRLF after the previous part up to the boundary line.
            String bl = new String(boundary, StandardCharsets.ISO_8859_1);
            int lines = 0;
            while (true) {
                String line = readLine();
                if (line.equals(bl)) break;
                if (line.equals(bl + "--")) throw new EOFException("stream ended");
                if (!line.isEmpty() && ++lines > 64) throw new IOException("no multipart boundary in the stream");
            }
        }
        boundaryConsumed = false;
        int length = -1;
        while (true) {
            String h = readLine();
            if (h.isEmpty()) break;
            int colon = h.indexOf(':');
            if (colon > 0 && h.substring(0, colon).trim().equalsIgnoreCase("Content-Length")) {
                try {
                    length = Integer.parseInt(h.substring(colon + 1).trim());
                } catch (NumberFormatException e) {
                    throw new IOException("bad Content-Length: " + h);
                }
                if (length < 0 || length > MAX_PART) throw new IOException("part too large: " + h);
            }
        }
        if (length >= 0) {
            byte[] b = in.readNBytes(length);
            if (b.length < length) throw new EOFException("stream ended");
            return b;
        }
        return readUntilBoundary();
    }

    /** Body bytes up to CRLF + boundary; consumes the boundary line. */
    private byte[] readUntilBoundary() throws IOException {
        byte[] delim = new byte[boundary.length + 2];
        delim[0] = '\r';
        delim[1] = '\n';
        System.arraycopy(boundary, 0, delim, 2, boundary.length);
        ByteArrayOutputStream out = new ByteArrayOutputStream(1 << 16);
        int matched = 0;
        while (true) {
            int c = in.read();
            if (c < 0) throw new EOFException("stream ended");
            if (c == (delim[matched] & 0xFF)) {
                if (++matched == delim.length) break;
            } else {
                if (matched > 0) {
                    out.write(delim, 0, matched);
                    matched = c == delim[0] ? 1 : 0;
                    if (matched == 0) out.write(c);
                } else out.write(c);
            }
            if (out.size() > MAX_PART) throw new IOException("part larger than " + MAX_PART + " bytes");
        }
        String rest = readLine(); // "" or "--" (the closing boundary)
        if (rest.equals("--")) throw new EOFException("stream ended");
        boundaryConsumed = true;
        return out.toByteArray();
    }

    private String readLine() throws IOException {
        StringBuilder sb = new StringBuilder();
        while (true) {
            int c = in.read();
            if (c < 0) throw new EOFException("stream ended");
            if (c == '\n') break;
            if (c != '\r') sb.append((char) c);
            if (sb.length() > MAX_LINE) throw new IOException("header line longer than " + MAX_LINE);
        }
        return sb.toString();
    }

    private void drop() {
        Socket c = connection;
        connection = null;
        in = null;
        closeQuietly(c);
        if (backoff.isZero()) backoff = backoffInitial;
        retryAtNanos = System.nanoTime() + Math.min(backoff.toNanos(), backoffInitial.toNanos());
    }

    @Override
    public void close() {
        closed = true;
        closeQuietly(connection); // a grab blocked in a read fails at once
    }

    private static void closeQuietly(Socket s) {
        if (s == null) return;
        try {
            s.close();
        } catch (IOException ignored) {
            // gone already
        }
    }
}

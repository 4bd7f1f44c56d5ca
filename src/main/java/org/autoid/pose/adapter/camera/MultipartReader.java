package org.autoid.pose.adapter.camera;

import java.io.ByteArrayOutputStream;
import java.io.EOFException;
import java.io.IOException;
import java.io.InputStream;
import java.nio.charset.StandardCharsets;
import java.util.Locale;

/**
 * Reads the parts of a {@code multipart/x-mixed-replace} body (RFC 2046 §5.1 as MJPEG servers write it),
 * leniently, because cameras and streamers bend it: the body is read as multipart whatever the response's
 * Content-Type said (ffmpeg's {@code -f mpjpeg} server says {@code application/octet-stream}); the boundary
 * is the first line of the body that starts with {@code --} (which is the header's boundary, with or without
 * its leading dashes, when the server keeps to the standard, and the only one when it declared none); parts with a {@code Content-Length} are read exactly, parts without one up to the next
 * boundary line (CRLF or bare LF before it); garbage between parts is skipped (up to 64 lines).
 * Not thread-safe; closing the underlying stream from another thread makes a blocked read fail.
 */
final class MultipartReader {
    static final int MAX_LINE = 8192, MAX_PART = 32 << 20;
    private static final int MAX_SKIPPED_LINES = 64;

    private final InputStream in;
    private final byte[] buf = new byte[1 << 16];
    private int pos, lim;
    private final String declared; // the header's boundary parameter, or null
    private byte[] boundary;       // "--" + boundary, as found in the body
    private boolean boundaryConsumed;
    private boolean ended;
    private long bytesRead;

    /** @param declaredBoundary the Content-Type's {@code boundary} parameter, or null to find it in the body */
    MultipartReader(InputStream in, String declaredBoundary) {
        this.in = in;
        this.declared = declaredBoundary;
    }

    /** The boundary line in use ({@code --xyz}), null until the first part has been found. */
    String boundaryLine() {
        return boundary == null ? null : new String(boundary, StandardCharsets.ISO_8859_1);
    }

    /** Body bytes read so far (to tell a silent stream from a slow one). */
    long bytesRead() {
        return bytesRead;
    }

    /** The next part's body; {@link EOFException} at the closing boundary or the end of the stream. */
    byte[] nextPart() throws IOException {
        if (ended) throw new EOFException("stream ended (closing boundary)");
        if (!boundaryConsumed) findBoundaryLine();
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
                    throw new IOException("bad part header '" + h + "'");
                }
                if (length < 0 || length > MAX_PART) throw new IOException("part too large: " + h);
            }
        }
        if (length >= 0) {
            byte[] b = new byte[length];
            readFully(b);
            return b;
        }
        return readUntilBoundary();
    }

    /** Skips the preamble (or the CRLF after the previous part) through the next boundary line. */
    private void findBoundaryLine() throws IOException {
        int skipped = 0;
        while (true) {
            if (boundary == null && skipped == 0 && lookingAtJpeg())
                throw new IOException("the body is a single JPEG image, not a multipart stream (a snapshot URL?)");
            String line = readLine().stripTrailing();
            if (boundary == null) {
                if (line.startsWith("--") && line.length() > 2) {
                    boundary = line.getBytes(StandardCharsets.ISO_8859_1);
                    return;
                }
            } else {
                String b = boundaryLine();
                if (line.equals(b)) return;
                if (line.equals(b + "--")) throw new EOFException("stream ended (closing boundary)");
            }
            if (!line.isEmpty() && ++skipped > MAX_SKIPPED_LINES)
                throw new IOException(boundary == null
                        ? (declared == null ? "no multipart boundary line in the body" : "boundary '" + declared + "' not found in the body")
                        : "lost the multipart boundary " + boundaryLine());
        }
    }

    private boolean lookingAtJpeg() throws IOException {
        if (lim - pos < 2 && !fill(2)) return false;
        return (buf[pos] & 0xFF) == 0xFF && (buf[pos + 1] & 0xFF) == 0xD8;
    }

    /** Body bytes up to (CR)LF + boundary; consumes the boundary line. */
    private byte[] readUntilBoundary() throws IOException {
        byte[] delim = new byte[boundary.length + 1];
        delim[0] = '\n';
        System.arraycopy(boundary, 0, delim, 1, boundary.length);
        ByteArrayOutputStream out = new ByteArrayOutputStream(1 << 16);
        int matched = 0;
        while (true) {
            if (pos == lim && !fill(1)) throw new EOFException("stream ended inside a part");
            byte c = buf[pos++];
            if (c == delim[matched]) {
                if (++matched == delim.length) break;
            } else if (matched > 0) {
                out.write(delim, 0, matched);
                matched = c == delim[0] ? 1 : 0;
                if (matched == 0) out.write(c);
            } else {
                out.write(c);
            }
            if (out.size() > MAX_PART) throw new IOException("part larger than " + MAX_PART + " bytes");
        }
        String rest = readLine().trim(); // "" or "--" (the closing boundary)
        if (rest.equals("--")) ended = true; // this part is whole; the next call ends
        boundaryConsumed = true;
        byte[] b = out.toByteArray();
        int n = b.length > 0 && b[b.length - 1] == '\r' ? b.length - 1 : b.length;
        return n == b.length ? b : java.util.Arrays.copyOf(b, n);
    }

    private void readFully(byte[] b) throws IOException {
        int off = 0;
        while (off < b.length) {
            if (pos == lim && !fill(1)) throw new EOFException("stream ended inside a part");
            int n = Math.min(lim - pos, b.length - off);
            System.arraycopy(buf, pos, b, off, n);
            pos += n;
            off += n;
        }
    }

    private String readLine() throws IOException {
        StringBuilder sb = new StringBuilder();
        while (true) {
            if (pos == lim && !fill(1)) throw new EOFException("stream ended");
            byte c = buf[pos++];
            if (c == '\n') break;
            if (c != '\r') sb.append((char) (c & 0xFF));
            if (sb.length() > MAX_LINE) throw new IOException("line longer than " + MAX_LINE + " bytes where a header or boundary was expected");
        }
        return sb.toString();
    }

    /** Makes at least {@code need} bytes available (compacting the buffer); false at the end of the stream. */
    private boolean fill(int need) throws IOException {
        if (pos > 0) {
            System.arraycopy(buf, pos, buf, 0, lim - pos);
            lim -= pos;
            pos = 0;
        }
        while (lim < need) {
            int n = in.read(buf, lim, buf.length - lim);
            if (n < 0) return false;
            lim += n;
            bytesRead += n;
        }
        return true;
    }

    /** The boundary parameter of a multipart content type, or null (also for a type that is not multipart). */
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
}

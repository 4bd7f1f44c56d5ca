package org.autoid.pose.adapter.camera;

import java.io.EOFException;
import java.io.IOException;
import java.io.InputStream;

/** HTTP/1.1 chunked transfer decoding (RFC 9112 §7.1); trailers are skipped. */
final class ChunkedInputStream extends InputStream {
    private final InputStream in;
    private long left; // bytes left in the current chunk
    private boolean eof;

    ChunkedInputStream(InputStream in) {
        this.in = in;
    }

    @Override
    public int read() throws IOException {
        byte[] b = new byte[1];
        int n = read(b, 0, 1);
        return n < 0 ? -1 : b[0] & 0xFF;
    }

    @Override
    public int read(byte[] b, int off, int len) throws IOException {
        if (eof) return -1;
        if (left == 0) {
            String size = line();
            int semi = size.indexOf(';');
            if (semi >= 0) size = size.substring(0, semi);
            try {
                left = Long.parseLong(size.trim(), 16);
            } catch (NumberFormatException e) {
                throw new IOException("bad chunk size '" + size + "'");
            }
            if (left < 0) throw new IOException("bad chunk size");
            if (left == 0) {
                while (!line().isEmpty()) {
                    // trailer fields
                }
                eof = true;
                return -1;
            }
        }
        int n = in.read(b, off, (int) Math.min(len, left));
        if (n < 0) throw new EOFException("stream ended inside a chunk");
        left -= n;
        if (left == 0) line(); // CRLF after the chunk
        return n;
    }

    private String line() throws IOException {
        StringBuilder sb = new StringBuilder();
        while (true) {
            int c = in.read();
            if (c < 0) throw new EOFException("stream ended");
            if (c == '\n') return sb.toString();
            if (c != '\r') sb.append((char) c);
            if (sb.length() > 4096) throw new IOException("chunk header too long");
        }
    }

    @Override
    public void close() throws IOException {
        in.close();
    }
}

package org.autoid.pose.adapter.reader.llrp;

import java.util.Arrays;

/**
 * Cuts a byte stream into LLRP frames (LLRP 1.0.1 §4: a 10-byte header of 3 reserved bits,
 * 3 version bits, a 10-bit message type, a 32-bit length counting the whole frame and a 32-bit
 * message ID). Pure: no I/O, no clock.
 *
 * <p>A header whose version is not 1 (LLRP 1.0.1; a 1.1 reader also speaks version 1 until
 * asked otherwise) or whose length is below 10 or above {@code maxFrame} cannot start a frame:
 * the stream is out of step and {@link #next()} throws. The framer never buffers more than
 * one frame of at most {@code maxFrame} bytes plus what one read delivered.
 */
public final class LlrpFramer {
    public static final int HEADER_BYTES = 10;
    public static final int VERSION = 1;
    /** Large enough for a report of thousands of tags; a length beyond it is taken as a broken frame. */
    public static final int DEFAULT_MAX_FRAME = 1 << 20;

    private final int maxFrame;
    private byte[] buffer = new byte[4096];
    private int length;

    public LlrpFramer() {
        this(DEFAULT_MAX_FRAME);
    }

    public LlrpFramer(int maxFrame) {
        if (maxFrame < HEADER_BYTES) throw new IllegalArgumentException("maxFrame >= " + HEADER_BYTES);
        this.maxFrame = maxFrame;
    }

    public void feed(byte[] data, int offset, int count) {
        if (length + count > buffer.length) buffer = Arrays.copyOf(buffer, Math.max(buffer.length * 2, length + count));
        System.arraycopy(data, offset, buffer, length, count);
        length += count;
    }

    /**
     * The next complete frame (header included), or null when more bytes are needed.
     *
     * @throws LlrpProtocolException when the buffered bytes cannot start a frame
     */
    public byte[] next() throws LlrpProtocolException {
        if (length < 6) return null;
        int version = (buffer[0] >> 2) & 0x7;
        int type = ((buffer[0] & 0x3) << 8) | (buffer[1] & 0xFF);
        long frameLength = lengthField(buffer);
        if (version != VERSION) {
            throw new LlrpProtocolException("malformed LLRP frame: version " + version + " (expected " + VERSION
                    + "), header " + hex(buffer, Math.min(length, HEADER_BYTES)));
        }
        if (frameLength < HEADER_BYTES || frameLength > maxFrame) {
            throw new LlrpProtocolException("malformed LLRP frame: length field " + frameLength + " (type " + type
                    + ") outside " + HEADER_BYTES + ".." + maxFrame + " bytes");
        }
        if (length < frameLength) return null;
        int n = (int) frameLength;
        byte[] frame = Arrays.copyOf(buffer, n);
        System.arraycopy(buffer, n, buffer, 0, length - n);
        length -= n;
        if (buffer.length > 65536 && length < 4096) buffer = Arrays.copyOf(buffer, 4096);
        return frame;
    }

    /** Bytes of an unfinished frame are waiting. */
    public boolean hasPartial() {
        return length > 0;
    }

    /** How many bytes the unfinished frame says it has (0 when not even its length has arrived). */
    public long expected() {
        return length < 6 ? 0 : lengthField(buffer);
    }

    public int buffered() {
        return length;
    }

    public void clear() {
        length = 0;
    }

    static long lengthField(byte[] b) {
        return ((b[2] & 0xFFL) << 24) | ((b[3] & 0xFFL) << 16) | ((b[4] & 0xFFL) << 8) | (b[5] & 0xFFL);
    }

    /** The message type of a frame (10 bits). */
    public static int type(byte[] frame) {
        return ((frame[0] & 0x3) << 8) | (frame[1] & 0xFF);
    }

    static String hex(byte[] b, int n) {
        StringBuilder sb = new StringBuilder();
        for (int i = 0; i < n; i++) sb.append(String.format(java.util.Locale.ROOT, "%02X", b[i] & 0xFF));
        return sb.toString();
    }
}

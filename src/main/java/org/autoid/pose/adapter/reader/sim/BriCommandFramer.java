package org.autoid.pose.adapter.reader.sim;

import java.nio.charset.StandardCharsets;
import java.util.function.Consumer;

/**
 * Cuts the bytes a host sends into BRI command lines, as the reader does. Pure logic.
 * With the TTY attribute on, CR and LF both end a command (so a host sending CRLF runs an
 * extra empty command, which answers a second {@code OK>}); with TTY off only LF does and
 * CRs are dropped. A command over 255 characters or with non-ASCII bytes is passed on as
 * {@link #OVERFLOW} / {@link #BAD_BYTES} so the interpreter answers {@code ERR}.
 */
final class BriCommandFramer {
    static final int MAX_COMMAND = 255;
    static final String OVERFLOW = "\u0000OVERFLOW";
    static final String BAD_BYTES = "\u0000BADBYTES";

    private final byte[] line = new byte[MAX_COMMAND];
    private int length;
    private boolean overflow;
    private boolean badBytes;

    void feed(byte[] data, int offset, int count, boolean tty, Consumer<String> out) {
        for (int i = offset; i < offset + count; i++) {
            int b = data[i] & 0xFF;
            if (b == '\n' || (b == '\r' && tty)) {
                out.accept(overflow ? OVERFLOW : badBytes ? BAD_BYTES
                        : new String(line, 0, length, StandardCharsets.US_ASCII));
                length = 0;
                overflow = false;
                badBytes = false;
            } else if (b == '\r') {
                // TTY off: CR is not a line end; drop it
            } else if (length < MAX_COMMAND) {
                if (b != '\t' && (b < 0x20 || b > 0x7E)) badBytes = true;
                line[length++] = (byte) b;
            } else {
                overflow = true;
            }
        }
    }
}

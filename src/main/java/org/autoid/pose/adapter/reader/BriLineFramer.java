package org.autoid.pose.adapter.reader;

import java.nio.charset.StandardCharsets;
import java.util.function.Consumer;

/**
 * Cuts the reader's byte stream into lines. Pure logic, no I/O, so it can be fuzzed.
 *
 * <p>BRI reply lines end in CRLF; we accept CR, LF or both (empty lines are dropped, which
 * swallows the second half of a CRLF). BRI is ASCII and IM5 lines are at most 255 characters,
 * so a longer line or one with bytes outside printable ASCII (plus TAB) is reported as a bad
 * frame instead of a line; either way the framer resynchronises at the next line end, so a
 * good line after garbage is never lost. The {@code OK>} prompt is emitted as soon as its
 * third character arrives, even if its line end is late or missing, because it is what ends a
 * reply.
 */
public final class BriLineFramer {
    public static final int MAX_LINE = 255;
    private static final int PREVIEW = 40;

    private final byte[] line = new byte[MAX_LINE];
    private int length;
    private boolean tooLong;
    private boolean nonAscii;

    /** Feeds {@code count} bytes; every completed frame goes to {@code out}, in order. */
    public void feed(byte[] data, int offset, int count, Consumer<BriFrame> out) {
        for (int i = offset; i < offset + count; i++) {
            int b = data[i] & 0xFF;
            if (b == '\r' || b == '\n') {
                endLine(out);
                continue;
            }
            if (b != '\t' && (b < 0x20 || b > 0x7E)) {
                nonAscii = true;
                b = '?';
            }
            if (length < MAX_LINE) {
                line[length++] = (byte) b;
            } else {
                tooLong = true;
            }
            if (length == 3 && !tooLong && !nonAscii && line[0] == 'O' && line[1] == 'K' && line[2] == '>') {
                out.accept(BriFrame.line("OK>"));
                clear();
            }
        }
    }

    public void feed(byte[] data, Consumer<BriFrame> out) {
        feed(data, 0, data.length, out);
    }

    /** True when bytes of an unfinished line are buffered (a half line if the reply stops here). */
    public boolean hasPartialLine() {
        return length > 0 || tooLong || nonAscii;
    }

    /** The start of the unfinished line, for the log. */
    public String partialPreview() {
        return new String(line, 0, Math.min(length, PREVIEW), StandardCharsets.US_ASCII);
    }

    /** Forgets the unfinished line (after a timeout, before resynchronising). */
    public void reset() {
        clear();
    }

    private void endLine(Consumer<BriFrame> out) {
        if (tooLong) {
            out.accept(new BriFrame(BriFrame.Kind.TOO_LONG, partialPreview()));
        } else if (nonAscii) {
            out.accept(new BriFrame(BriFrame.Kind.NON_ASCII, partialPreview()));
        } else if (length > 0) {
            out.accept(BriFrame.line(new String(line, 0, length, StandardCharsets.US_ASCII)));
        }
        clear();
    }

    private void clear() {
        length = 0;
        tooLong = false;
        nonAscii = false;
    }
}

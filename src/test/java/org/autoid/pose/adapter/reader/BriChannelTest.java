package org.autoid.pose.adapter.reader;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;

import java.io.ByteArrayOutputStream;
import java.nio.charset.StandardCharsets;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

/** The exchange logic against hostile links that never stop talking. */
@Timeout(10)
class BriChannelTest {
    static final Duration TIMEOUT = Duration.ofMillis(50);

    /** A link that answers every read with the same bytes, forever. */
    static final class Flood implements BriLink {
        final byte[] chunk;
        final ByteArrayOutputStream written = new ByteArrayOutputStream();

        Flood(String chunk) {
            this.chunk = chunk.getBytes(StandardCharsets.ISO_8859_1);
        }

        @Override public int read(byte[] buffer) {
            int n = Math.min(buffer.length, chunk.length);
            System.arraycopy(chunk, 0, buffer, 0, n);
            return n;
        }
        @Override public void write(byte[] data) { written.writeBytes(data); }
        @Override public String describe() { return "flood"; }
        @Override public void close() { }
    }

    static void assertGivesUpInTime(BriLink link) {
        List<BriLine.Event> events = new ArrayList<>();
        BriChannel ch = new BriChannel(link, TIMEOUT, events::add);
        long t0 = System.nanoTime();
        assertThatThrownBy(() -> ch.command("READ"))
                .isInstanceOfSatisfying(BriProtocolException.class, e -> assertThat(e.linkLost()).isTrue());
        assertThat(Duration.ofNanos(System.nanoTime() - t0)).isLessThan(Duration.ofSeconds(3));
    }

    @Test
    void aNeverEndingLineDoesNotHang() {
        assertGivesUpInTime(new Flood("AAAAAAAAAAAAAAAA"));
    }

    @Test
    void aNeverEndingStreamOfLinesWithoutOkDoesNotHang() {
        assertGivesUpInTime(new Flood("H3005\r\n\u00ff\r\n"));
    }

    @Test
    void aNeverEndingStreamOfEventsDoesNotHang() {
        assertGivesUpInTime(new Flood("EVT:TAG H3005\r\n"));
    }

    @Test
    void sendsLfOnlyAndRejectsCommandsTheReaderCouldNotTake() throws Exception {
        PipedLink[] pair = PipedLink.pair("t");
        BriChannel ch = new BriChannel(pair[0], TIMEOUT, e -> { });
        pair[1].write("OK>\r\n".getBytes(StandardCharsets.US_ASCII));
        // the prompt already waiting is a stray one: drained before the command is sent
        pair[1].write("H3005\r\nOK>\r\n".getBytes(StandardCharsets.US_ASCII));
        assertThatThrownBy(() -> ch.command("X".repeat(256))).isInstanceOf(IllegalArgumentException.class);
        assertThatThrownBy(() -> ch.command("READ\r")).isInstanceOf(IllegalArgumentException.class);
        byte[] buf = new byte[100];
        assertThat(pair[1].read(buf)).isZero();
        assertThatThrownBy(() -> ch.command("READ")).isInstanceOf(BriProtocolException.class); // nothing answers
        int n = pair[1].read(buf);
        assertThat(new String(buf, 0, n, StandardCharsets.US_ASCII)).startsWith("READ\nPING\n");
    }
}

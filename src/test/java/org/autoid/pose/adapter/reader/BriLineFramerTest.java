package org.autoid.pose.adapter.reader;

import org.junit.jupiter.api.Test;

import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.List;

import static org.assertj.core.api.Assertions.assertThat;

class BriLineFramerTest {
    private final BriLineFramer framer = new BriLineFramer();
    private final List<BriFrame> frames = new ArrayList<>();

    private void feed(String s) {
        framer.feed(s.getBytes(StandardCharsets.ISO_8859_1), frames::add);
    }

    @Test
    void crlfLfAndCrAllEndLinesAndEmptyLinesAreDropped() {
        feed("H3005\r\nNOTAG\nERR\r\r\n\nOK>\r\n");
        assertThat(frames).containsExactly(BriFrame.line("H3005"), BriFrame.line("NOTAG"), BriFrame.line("ERR"), BriFrame.line("OK>"));
    }

    @Test
    void linesMaySpanChunks() {
        feed("1 H30");
        assertThat(frames).isEmpty();
        assertThat(framer.hasPartialLine()).isTrue();
        assertThat(framer.partialPreview()).isEqualTo("1 H30");
        feed("05\r");
        feed("\n");
        assertThat(frames).containsExactly(BriFrame.line("1 H3005"));
        assertThat(framer.hasPartialLine()).isFalse();
    }

    @Test
    void thePromptCountsAsSoonAsItArrivesEvenWithoutItsLineEnd() {
        feed("H3005\r\nOK>");
        assertThat(frames).containsExactly(BriFrame.line("H3005"), BriFrame.line("OK>"));
        assertThat(framer.hasPartialLine()).isFalse();
    }

    @Test
    void aLineOf255IsFineAnd256IsTooLongThenTheFramerResynchronises() {
        String ok = "H" + "A".repeat(254);
        feed(ok + "\r\n" + "H" + "B".repeat(255) + "\r\nH3005\r\n");
        assertThat(frames).hasSize(3);
        assertThat(frames.get(0)).isEqualTo(BriFrame.line(ok));
        assertThat(frames.get(1).kind()).isEqualTo(BriFrame.Kind.TOO_LONG);
        assertThat(frames.get(2)).isEqualTo(BriFrame.line("H3005"));
    }

    @Test
    void nonAsciiBytesSpoilTheirLineOnly() {
        feed("H30\u00e905\r\nH3005\r\nA\u0000B\r\n");
        assertThat(frames).extracting(BriFrame::kind)
                .containsExactly(BriFrame.Kind.NON_ASCII, BriFrame.Kind.LINE, BriFrame.Kind.NON_ASCII);
        assertThat(frames.get(0).text()).isEqualTo("H30?05");
    }

    @Test
    void resetForgetsAHalfLine() {
        feed("H30");
        framer.reset();
        feed("OK>\r\n");
        assertThat(frames).containsExactly(BriFrame.line("OK>"));
    }
}

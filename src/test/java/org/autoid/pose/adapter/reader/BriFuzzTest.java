package org.autoid.pose.adapter.reader;

import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;
import net.jqwik.api.constraints.IntRange;
import net.jqwik.api.constraints.Size;

import java.io.ByteArrayOutputStream;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.List;

import static org.assertj.core.api.Assertions.assertThat;

/** Random bytes and BRI-like lines into the framer and parser (pure logic, no I/O). */
class BriFuzzTest {

    /** Feeds {@code bytes} in chunks of {@code chunk} bytes, parsing every frame. */
    static List<BriFrame> frameAndParse(byte[] bytes, int chunk) {
        BriLineFramer framer = new BriLineFramer();
        List<BriFrame> frames = new ArrayList<>();
        for (int i = 0; i < bytes.length; i += chunk) {
            framer.feed(bytes, i, Math.min(chunk, bytes.length - i), frames::add);
        }
        for (BriFrame f : frames) {
            assertThat(f.text().length()).isLessThanOrEqualTo(BriLineFramer.MAX_LINE);
            if (f.isLine()) BriReplyParser.parse(f.text());
        }
        return frames;
    }

    @Property(tries = 500)
    void randomBytesNeverBreakTheFramerOrParser(@ForAll @Size(max = 2000) byte[] bytes,
                                                @ForAll @IntRange(min = 1, max = 300) int chunk) {
        frameAndParse(bytes, chunk);
    }

    @Property(tries = 500)
    void aWellFormedTagLineAfterGarbageIsNeverLost(@ForAll @Size(max = 1000) byte[] garbage,
                                                  @ForAll("epc") String epc,
                                                  @ForAll @IntRange(min = 0, max = 8) int antenna,
                                                  @ForAll @IntRange(min = 1, max = 64) int chunk) {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        out.writeBytes(garbage);
        String line = (antenna > 0 ? antenna + " " : "") + "H" + epc;
        out.writeBytes(("\r\n" + line + "\r\nOK>\r\n").getBytes(StandardCharsets.US_ASCII));
        List<BriFrame> frames = frameAndParse(out.toByteArray(), chunk);
        assertThat(frames).hasSizeGreaterThanOrEqualTo(2);
        assertThat(frames.get(frames.size() - 1)).isEqualTo(BriFrame.line("OK>"));
        BriFrame tagFrame = frames.get(frames.size() - 2);
        assertThat(tagFrame).isEqualTo(BriFrame.line(line));
        assertThat(BriReplyParser.parse(tagFrame.text())).isEqualTo(new BriLine.Tag(epc, antenna));
    }

    @Property(tries = 500)
    void briLikeLinesParseToSomethingAndRoundTripTags(@ForAll("briLikeLine") String line) {
        BriLine parsed = BriReplyParser.parse(line);
        assertThat(parsed).isNotNull();
        if (parsed instanceof BriLine.Tag t) {
            assertThat(TagRead.isValidHex(t.epcHex())).isTrue();
            assertThat(line).containsIgnoringCase(t.epcHex());
        }
    }

    @Provide
    Arbitrary<String> epc() {
        return Arbitraries.strings().withChars("0123456789ABCDEF").ofLength(24);
    }

    @Provide
    Arbitrary<String> briLikeLine() {
        Arbitrary<String> token = Arbitraries.oneOf(
                Arbitraries.of("OK>", "NOTAG", "ERR", "RDERR", "MEMOVRN", "EVT:", "EVT:TAG", "TAG", "H", " ", "  ", ",", "\t", "=",
                        "ANTTRIES=3", "IM5", "\"", "1", "12", "999", "1234"),
                Arbitraries.strings().withChars("0123456789ABCDEFabcdefH").ofMinLength(1).ofMaxLength(30),
                Arbitraries.strings().ascii().ofMaxLength(10));
        return token.list().ofMaxSize(8).map(l -> String.join("", l))
                .filter(s -> s.indexOf('\r') < 0 && s.indexOf('\n') < 0);
    }
}

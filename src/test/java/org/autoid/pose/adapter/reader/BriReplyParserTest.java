package org.autoid.pose.adapter.reader;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;

import java.util.Optional;

import static org.assertj.core.api.Assertions.assertThat;

class BriReplyParserTest {
    static final String EPC = "3005FB63AC1F3681EC880468";

    @Test
    void tagLinesInTheThreeForms() {
        assertThat(BriReplyParser.parse("H" + EPC)).isEqualTo(new BriLine.Tag(EPC, 0));
        assertThat(BriReplyParser.parse("2 H" + EPC)).isEqualTo(new BriLine.Tag(EPC, 2));
        assertThat(BriReplyParser.parse("H" + EPC + " 3")).isEqualTo(new BriLine.Tag(EPC, 3));
        assertThat(BriReplyParser.parse("h" + EPC.toLowerCase())).isInstanceOf(BriLine.Text.class);
        assertThat(BriReplyParser.parse("H" + EPC.toLowerCase())).isEqualTo(new BriLine.Tag(EPC, 0));
    }

    @Test
    void oddLengthOrNonHexIsNotATag() {
        assertThat(BriReplyParser.parse("H300")).isInstanceOf(BriLine.Text.class);
        assertThat(BriReplyParser.parse("H30G5")).isInstanceOf(BriLine.Text.class);
        assertThat(BriReplyParser.parse("TAG ID:H3005")).isInstanceOf(BriLine.Text.class);
        assertThat(BriReplyParser.parse("1 2 H3005")).isInstanceOf(BriLine.Text.class);
    }

    @ParameterizedTest
    @ValueSource(strings = {"ERR", "RDERR", "WRERR", "PVERR", "PWERR", "CKERR", "MERR", "ADERR", "MEMOVRN"})
    void errorCodes(String code) {
        assertThat(BriReplyParser.parse(code)).isEqualTo(new BriLine.Error(code));
    }

    @Test
    void promptNoTagAndText() {
        assertThat(BriReplyParser.parse("OK>")).isInstanceOf(BriLine.Prompt.class);
        assertThat(BriReplyParser.parse("NOTAG")).isInstanceOf(BriLine.NoTag.class);
        assertThat(BriReplyParser.parse("IM5 RFID Reader Ver 9.11")).isEqualTo(new BriLine.Text("IM5 RFID Reader Ver 9.11"));
        assertThat(BriReplyParser.parse("ANTTRIES=3")).isEqualTo(new BriLine.Text("ANTTRIES=3"));
    }

    @Test
    void events() {
        assertThat(BriReplyParser.parse("EVT:TAG H" + EPC))
                .isEqualTo(new BriLine.Event("TAG", "H" + EPC, Optional.of(new BriLine.Tag(EPC, 0))));
        assertThat(BriReplyParser.parse("EVT:TAG 3 H" + EPC))
                .isEqualTo(new BriLine.Event("TAG", "3 H" + EPC, Optional.of(new BriLine.Tag(EPC, 3))));
        BriLine trig = BriReplyParser.parse("EVT:TRIGGER dock GPIO 15");
        assertThat(trig).isEqualTo(new BriLine.Event("TRIGGER", "dock GPIO 15", Optional.empty()));
        assertThat(((BriLine.Event) trig).raw()).isEqualTo("EVT:TRIGGER dock GPIO 15");
        assertThat(BriReplyParser.parse("EVT: ANTENNA FAULT 2"))
                .isEqualTo(new BriLine.Event("ANTENNA", "FAULT 2", Optional.empty()));
        assertThat(BriReplyParser.parse("EVT:TAG garbage"))
                .isEqualTo(new BriLine.Event("TAG", "garbage", Optional.empty()));
    }

    @Test
    void tagReadValidatesHex() {
        assertThat(new TagRead("h3005fb63ac1f3681ec880468", 1, java.time.Instant.EPOCH).epcHex()).isEqualTo(EPC);
        assertThat(new TagRead(EPC, 1, java.time.Instant.EPOCH).is96Bit()).isTrue();
        assertThat(TagRead.isValidHex("300")).isFalse();
        assertThat(TagRead.isValidHex("")).isFalse();
        assertThat(TagRead.isValidHex("30XY")).isFalse();
        assertThat(TagRead.isValidHex("3005")).isTrue();
    }
}

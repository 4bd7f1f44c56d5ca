package org.autoid.pose.core.autoid;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

import java.util.List;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

class NaptrRegexpTest {
    @Test
    void onsStyleWholeStringReplacement() {
        assertThat(NaptrRegexp.parse("!^.*$!http://pml.example.com/pml/12345.xml!").apply("urn:epc:id:gid:1.2.3"))
                .contains("http://pml.example.com/pml/12345.xml");
    }

    @Test
    void backReferencesAndOtherDelimiters() {
        assertThat(NaptrRegexp.parse("#^urn:epc:id:gid:([0-9]+)\\.([0-9]+)\\.([0-9]+)$#http://h/\\1/\\2/\\3.pml#")
                .apply("urn:epc:id:gid:7.8.9")).contains("http://h/7/8/9.pml");
        // an escaped delimiter is a literal inside the expression
        assertThat(NaptrRegexp.parse("!a\\!b!X!").apply("za!bz")).contains("zXz");
        assertThat(NaptrRegexp.parse("!GID!gid!i").apply("urn:epc:id:gid:1")).contains("urn:epc:id:gid:1".replace("gid", "gid"));
        assertThat(NaptrRegexp.parse("!GID!x!i").apply("a.gid.b")).contains("a.x.b");
    }

    @Test
    void noMatchIsEmpty() {
        assertThat(NaptrRegexp.parse("!^sgtin$!x!").apply("gid")).isEmpty();
    }

    @ParameterizedTest
    @CsvSource(delimiter = '|', value = {
            "!^.*$http://x|three '!' delimiters",
            "^.*$|three '^' delimiters",
            "1abc1x1|delimiter '1'",
            "!^.*$!x!g|unknown regexp flags",
            "!([a-z]!x!|bad regular expression",
            "!^(.*)$!http://x/\\2!|back-reference",
    })
    void malformed(String regexp, String problem) {
        assertThatThrownBy(() -> NaptrRegexp.parse(regexp)).isInstanceOf(IllegalArgumentException.class)
                .hasMessageContaining(problem);
    }

    @Test
    void selectionFiltersByFlagAndServiceThenSortsByOrderAndPreference() {
        NaptrRecord a = new NaptrRecord(20, 5, "u", "EPC+pml", "!^.*$!http://a!", ".", 60);
        NaptrRecord b = new NaptrRecord(10, 50, "U", "epc+PML", "!^.*$!http://b!", ".", 60);
        NaptrRecord c = new NaptrRecord(10, 10, "u", "EPC+pml", "!^.*$!http://c!", ".", 60);
        NaptrRecord notU = new NaptrRecord(1, 1, "s", "EPC+pml", "", "x.", 60);
        NaptrRecord other = new NaptrRecord(1, 1, "u", "EPC+html", "!^.*$!http://h!", ".", 60);
        assertThat(NaptrSelection.select(List.of(a, b, c, notU, other), "EPC+pml")).containsExactly(c, b, a);
        assertThat(NaptrSelection.select(List.of(a, b, c, notU, other), "EPC+html")).containsExactly(other);
        assertThat(NaptrSelection.select(List.of(notU), "EPC+pml")).isEmpty();
    }
}

package org.autoid.pose.core.vision;

import org.junit.jupiter.api.Test;

import java.util.Locale;

import static org.assertj.core.api.Assertions.assertThat;

/** A {@link Reason} formats to exactly the text the eager concatenations and formats it replaced gave (issue 16). */
class ReasonTest {
    @Test
    void formatsAsTheEagerTextDid() {
        Reason cell = new Reason().of("cell %d not uniform (%d of 9 samples marker-coloured, %d surround-coloured)").i(2).i(4).i(3);
        assertThat(cell.format()).isEqualTo("cell " + 2 + " not uniform (" + 4 + " of 9 samples marker-coloured, " + 3 + " surround-coloured)");
        Reason seen = new Reason().copy(MarkerDetector.SEEN, cell);
        assertThat(seen.format()).isEqualTo(MarkerDetector.SEEN + cell.format());
        assertThat(seen.startsWith(MarkerDetector.SEEN)).isTrue();
        assertThat(cell.startsWith(MarkerDetector.SEEN)).isFalse();

        Reason blur = new Reason().of("blur model: patterns %d%d%d%d%d and %d%d%d%d%d fit almost equally (ratio %.2f)")
                .i(1).i(0).i(1).i(1).i(0).i(0).i(1).i(1).i(0).i(1).d(1.4567);
        assertThat(blur.format()).isEqualTo(String.format(Locale.ROOT, "blur model: patterns %s and %s fit almost equally (ratio %.2f)", "10110", "01101", 1.4567));
        assertThat(new Reason().copy(seen).and("; ", blur).format()).isEqualTo(seen.format() + "; " + blur.format());
        assertThat(new Reason().of("cells read side %d, but ").i(5).and("", blur).format()).isEqualTo("cells read side " + 5 + ", but " + blur.format());
        Reason aspect = new Reason().of("refined aspect %.2f, not 7:3").d(2.91);
        assertThat(new Reason().copy(aspect).and("; blur model's corners have aspect %.2f, not 7:3").d(1.7).format())
                .isEqualTo(String.format(Locale.ROOT, "%s; blur model's corners have aspect %.2f, not 7:3", aspect.format(), 1.7));
        // Without arguments a text is not a format: a '%' in it stays.
        assertThat(new Reason().of("100% glare").format()).isEqualTo("100% glare");
        assertThat(new Reason().of("glare over cell %d (x)").i(1).mentions("glare")).isTrue();
        assertThat(new Reason().of("frame band broken at the start end").mentions("glare")).isFalse();
    }

    @Test
    void aCopyIsNotLinkedToItsSource() {
        Reason a = new Reason().of("module %.1f px too small").d(2.25), b = new Reason().copy(a);
        a.of("outer edges not found");
        assertThat(b.format()).isEqualTo("module 2.3 px too small");
        a.clear();
        assertThat(a.format()).isNull();
        assertThat(a.isSet()).isFalse();
    }
}

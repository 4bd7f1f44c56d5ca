package org.autoid.pose.core.autoid;

import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.IntRange;
import net.jqwik.api.constraints.LongRange;
import org.junit.jupiter.api.Test;

import java.util.List;

import static org.assertj.core.api.Assertions.assertThat;

class EpcBitLayoutTest {
    @Test
    void gid96FieldsAsTheTagDataStandardLaysThemOut() {
        Epc e = Epc.parse("urn:epc:id:gid:95100000.12345.1");
        List<EpcBitLayout.Field> f = EpcBitLayout.of(e);
        assertThat(f).extracting(EpcBitLayout.Field::name)
                .containsExactly("header", "general manager number", "object class", "serial number");
        assertThat(f).extracting(EpcBitLayout.Field::length).containsExactly(8, 28, 24, 36);
        assertThat(f.get(0).bits()).isEqualTo("00110101");
        assertThat(f.get(1).value()).isEqualTo("95100000");
        assertThat(Long.parseLong(f.get(2).bits(), 2)).isEqualTo(12345);
        assertThat(Long.parseLong(f.get(3).bits(), 2)).isEqualTo(1);
    }

    @Test
    void sgtinAndSsccSplitByTheirPartition() {
        List<EpcBitLayout.Field> s = EpcBitLayout.of(Epc.parse("urn:epc:tag:sgtin-96:3.0614141.812345.6789"));
        assertThat(s).extracting(EpcBitLayout.Field::name)
                .containsExactly("header", "filter", "partition", "company prefix", "item reference", "serial number");
        assertThat(s).extracting(EpcBitLayout.Field::length).containsExactly(8, 3, 3, 24, 20, 38);
        assertThat(s.get(1).value()).isEqualTo("3");
        assertThat(s.get(3).value()).isEqualTo("0614141");
        assertThat(Long.parseLong(s.get(3).bits(), 2)).isEqualTo(614141);
        List<EpcBitLayout.Field> c = EpcBitLayout.of(Epc.parse("urn:epc:tag:sscc-96:0.0614141.1234567890"));
        assertThat(c).extracting(EpcBitLayout.Field::length).containsExactly(8, 3, 3, 24, 34, 24);
        assertThat(c.get(5).bits()).isEqualTo("0".repeat(24));
    }

    @Property(tries = 200)
    void theFieldsTileThe96BitsInOrder(@ForAll @LongRange(min = 0, max = (1L << 28) - 1) long manager,
                                      @ForAll @LongRange(min = 0, max = (1L << 24) - 1) long cls,
                                      @ForAll @LongRange(min = 0, max = (1L << 36) - 1) long serial,
                                      @ForAll @IntRange(min = 0, max = 7) int filter) {
        for (Epc e : List.of(new Gid96(manager, cls, serial),
                new Sgtin96(filter, String.format("%07d", manager % 10_000_000), String.format("%06d", cls % 1_000_000), serial % (1L << 38)))) {
            List<EpcBitLayout.Field> f = EpcBitLayout.of(e);
            StringBuilder all = new StringBuilder();
            int at = 0;
            for (EpcBitLayout.Field x : f) {
                assertThat(x.offset()).isEqualTo(at);
                assertThat(x.bits()).hasSize(x.length());
                at += x.length();
                all.append(x.bits());
            }
            assertThat(all.toString()).isEqualTo(EpcBitLayout.bits(e.toHex()));
        }
    }
}

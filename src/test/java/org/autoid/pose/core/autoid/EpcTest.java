package org.autoid.pose.core.autoid;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.junit.jupiter.params.provider.ValueSource;

import java.math.BigInteger;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

class EpcTest {

    @Test
    void sgtinMatchesTheTdsExample() {
        // TDS 1.x §14.5.1.1 example: urn:epc:tag:sgtin-96:3.0614141.812345.6789 = 3074257BF7194E4000001A85
        Epc e = Epc.parse("3074257BF7194E4000001A85");
        assertThat(e).isEqualTo(new Sgtin96(3, "0614141", "812345", 6789));
        assertThat(e.toTagUri()).isEqualTo("urn:epc:tag:sgtin-96:3.0614141.812345.6789");
        assertThat(e.toPureUri()).isEqualTo("urn:epc:id:sgtin:0614141.812345.6789");
        assertThat(((Sgtin96) e).partition()).isEqualTo(5);
        assertThat(Epc.parse("urn:epc:tag:sgtin-96:3.0614141.812345.6789").toHex()).isEqualTo("3074257BF7194E4000001A85");
    }

    @Test
    void ssccMatchesTheTdsExample() {
        Epc e = Epc.parse("urn:epc:tag:sscc-96:3.0614141.1234567890");
        assertThat(e.toHex()).isEqualTo("3174257BF4499602D2000000");
        assertThat(Epc.fromHex("3174257BF4499602D2000000")).isEqualTo(e);
        assertThat(e.toPureUri()).isEqualTo("urn:epc:id:sscc:0614141.1234567890");
    }

    @Test
    void gidLayoutIsHeaderManagerClassSerial() {
        Epc e = Epc.parse("urn:epc:id:gid:95100000.12345.1");
        BigInteger expected = BigInteger.valueOf(0x35).shiftLeft(88)
                .or(BigInteger.valueOf(95100000).shiftLeft(60))
                .or(BigInteger.valueOf(12345).shiftLeft(36))
                .or(BigInteger.ONE);
        assertThat(new BigInteger(e.toHex(), 16)).isEqualTo(expected);
        assertThat(e.toHex()).hasSize(24).isEqualTo("355AB1C60003039000000001");
        assertThat(e.toTagUri()).isEqualTo("urn:epc:tag:gid-96:95100000.12345.1");
        assertThat(Epc.parse("urn:epc:tag:gid-96:95100000.12345.1")).isEqualTo(e);
    }

    @Test
    void briFormWithHPrefixDecodes() {
        Epc e = Epc.parse("H3005FB63AC1F3681EC880468");
        assertThat(e.scheme()).isEqualTo(EpcScheme.SGTIN_96);
        assertThat(e.toHex()).isEqualTo("3005FB63AC1F3681EC880468");
        assertThat(Epc.parse("h3005fb63ac1f3681ec880468")).isEqualTo(e);
        Sgtin96 s = (Sgtin96) e;
        assertThat(s.companyPrefix()).hasSize(11); // partition 1
        assertThat(s.companyPrefix().length() + s.itemReference().length()).isEqualTo(13);
    }

    @Test
    void leadingZerosAreKept() {
        Epc e = Epc.parse("urn:epc:id:sgtin:0614141.000024.400");
        assertThat(((Sgtin96) e).itemReference()).isEqualTo("000024");
        assertThat(Epc.fromHex(e.toHex()).toPureUri()).isEqualTo("urn:epc:id:sgtin:0614141.000024.400");
        assertThat(e.epcClass().idpatUri()).isEqualTo("urn:epc:idpat:sgtin:0614141.000024.*");
    }

    @Test
    void epcClassDropsTheSerial() {
        assertThat(Epc.parse("urn:epc:id:gid:95100000.12345.1").epcClass())
                .isEqualTo(Epc.parse("urn:epc:id:gid:95100000.12345.99").epcClass());
        assertThat(Epc.parse("urn:epc:id:gid:95100000.12345.1").epcClass().idpatUri())
                .isEqualTo("urn:epc:idpat:gid:95100000.12345.*");
        assertThat(Epc.parse("urn:epc:id:sscc:0614141.1234567890").epcClass().idpatUri())
                .isEqualTo("urn:epc:idpat:sscc:0614141.1234567890");
    }

    @ParameterizedTest
    @CsvSource(delimiter = '|', value = {
            "99FFFFFFFFFFFFFFFFFFFFFF|unknown EPC header 0x99",
            "3074257BF7194E4000001A|has 22",
            "3074257BF7194E4000001A8500|has 26",
            "3074257BF7194E40000G1A85|non-hex",
            "H3074257BF7194E40000G1A8|non-hex",
            "''|non-hex",
            "307C257BF7194E4000001A85|partition value 7",
            "3174257BF4499602D2000001|reserved bits",
            // SGTIN partition 6 (6-digit prefix, 24-bit / 7-digit item reference): 0xFFFFFF > 9999999
            "301800003FFFFFC000000000|more than the 7 digits",
            "urn:epc:id:gid:95100000.12345|expected 3 dot-separated fields",
            "urn:epc:id:gid:268435456.1.1|out of range",
            "urn:epc:id:gid:095100000.12345.1|without leading zeros",
            "urn:epc:id:gid:1.16777216.1|out of range",
            "urn:epc:id:gid:1.1.68719476736|out of range",
            "urn:epc:id:sgtin:0614141.81234.6789|must have 6 digits",
            "urn:epc:id:sgtin:0614141.812345.274877906944|out of range",
            "urn:epc:id:sgtin:06141.81234567.1|6 to 12 digits",
            "urn:epc:id:sgtin:061414a.812345.1|decimal digits",
            "urn:epc:tag:sgtin-96:8.0614141.812345.6789|filter value",
            "urn:epc:tag:sgtin-96:0614141.812345.6789|expected 4",
            "urn:epc:id:sscc:0614141.123456789|must have 10 digits",
            "urn:epc:id:grai:0614141.12345.1|unsupported pure-identity scheme",
            "urn:epc:tag:gid-64:1.1.1|unsupported tag scheme",
            "urn:epc:raw:96.x3074257BF7194E4000001A85|urn:epc:id:",
            "urn:isbn:123|not an EPC URI",
    })
    void badInputIsRejectedNamingTheProblemAndTheInput(String input, String problem) {
        assertThatThrownBy(() -> Epc.parse(input))
                .isInstanceOf(EpcFormatException.class)
                .isInstanceOf(IllegalArgumentException.class)
                .hasMessageContaining(problem)
                .hasMessageContaining("'" + input.trim() + "'");
    }

    @ParameterizedTest
    @ValueSource(ints = {0, 1, 2, 3, 4, 5, 6})
    void everySgtinPartitionFixesTheDigitCounts(int partition) {
        String prefix = "1".repeat(12 - partition);
        String item = "0".repeat(partition) + "9";
        Sgtin96 s = new Sgtin96(partition % 8, prefix, item, 42);
        assertThat(s.partition()).isEqualTo(partition);
        Epc back = Epc.fromHex(s.toHex());
        assertThat(back).isEqualTo(s);
        assertThat(back.toTagUri()).isEqualTo("urn:epc:tag:sgtin-96:" + partition + "." + prefix + "." + item + ".42");
        // partition sits in bits 11..13 of the hex (after header and filter)
        int bits = Integer.parseInt(s.toHex().substring(2, 4), 16);
        assertThat((bits >> 2) & 7).isEqualTo(partition);
        assertThat(bits >> 5).isEqualTo(partition % 8);
    }
}

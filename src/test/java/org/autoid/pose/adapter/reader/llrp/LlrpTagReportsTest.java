package org.autoid.pose.adapter.reader.llrp;

import org.autoid.pose.adapter.reader.TagRead;
import org.llrp.ltk.generated.LLRPMessageFactory;
import org.llrp.ltk.generated.messages.RO_ACCESS_REPORT;
import org.llrp.ltk.generated.parameters.AntennaID;
import org.llrp.ltk.generated.parameters.C1G2_PC;
import org.llrp.ltk.generated.parameters.EPCData;
import org.llrp.ltk.generated.parameters.EPC_96;
import org.llrp.ltk.generated.parameters.FirstSeenTimestampUTC;
import org.llrp.ltk.generated.parameters.PeakRSSI;
import org.llrp.ltk.generated.parameters.TagReportData;
import org.llrp.ltk.types.BitArray_HEX;
import org.llrp.ltk.types.Integer96_HEX;
import org.llrp.ltk.types.SignedByte;
import org.llrp.ltk.types.UnsignedInteger;
import org.llrp.ltk.types.UnsignedLong_DATETIME;
import org.llrp.ltk.types.UnsignedShort;
import org.junit.jupiter.api.Test;

import java.time.Instant;

import static org.assertj.core.api.Assertions.assertThat;

/** TagReportData → TagRead, through a real encode/decode with the LLRP Toolkit. */
class LlrpTagReportsTest {
    static final Instant NOW = Instant.parse("2026-12-18T08:00:00Z");

    static TagReportData roundTrip(TagReportData d) throws Exception {
        RO_ACCESS_REPORT r = new RO_ACCESS_REPORT();
        r.addToTagReportDataList(d);
        r.setMessageID(new UnsignedInteger(1));
        RO_ACCESS_REPORT back = (RO_ACCESS_REPORT) LLRPMessageFactory.createLLRPMessage(r.encodeBinary());
        return back.getTagReportDataList().get(0);
    }

    static TagReportData epcData(String hex, Integer pc) {
        TagReportData d = new TagReportData();
        EPCData e = new EPCData();
        e.setEPC(new BitArray_HEX(hex));
        d.setEPCParameter(e);
        if (pc != null) {
            C1G2_PC p = new C1G2_PC();
            p.setPC_Bits(new UnsignedShort(pc));
            d.addToAirProtocolTagDataList(p);
        }
        return d;
    }

    @Test
    void epc96WithAntennaRssiAndReaderTime() throws Exception {
        TagReportData d = new TagReportData();
        EPC_96 e = new EPC_96();
        e.setEPC(new Integer96_HEX("3005fb63ac1f3681ec880468", 16));
        d.setEPCParameter(e);
        AntennaID a = new AntennaID();
        a.setAntennaID(new UnsignedShort(3));
        d.setAntennaID(a);
        PeakRSSI p = new PeakRSSI();
        p.setPeakRSSI(new SignedByte(-61));
        d.setPeakRSSI(p);
        FirstSeenTimestampUTC f = new FirstSeenTimestampUTC();
        f.setMicroseconds(new UnsignedLong_DATETIME(1_797_580_611_612_345L));
        d.setFirstSeenTimestampUTC(f);
        TagRead t = LlrpTagReports.toTagRead(roundTrip(d), NOW).orElseThrow();
        assertThat(t.epcHex()).isEqualTo("3005FB63AC1F3681EC880468");
        assertThat(t.antenna()).isEqualTo(3);
        assertThat(t.peakRssi()).hasValue(-61);
        assertThat(t.time()).isEqualTo(Instant.ofEpochSecond(1_797_580_611L, 612_345_000L));
    }

    @Test
    void withoutAntennaRssiOrTimeTheDefaultsApply() throws Exception {
        TagRead t = LlrpTagReports.toTagRead(roundTrip(epcData("E2801160600002054CC4A2F3", null)), NOW).orElseThrow();
        assertThat(t.epcHex()).isEqualTo("E2801160600002054CC4A2F3");
        assertThat(t.antenna()).isZero();
        assertThat(t.peakRssi()).isEmpty();
        assertThat(t.time()).isEqualTo(NOW);
    }

    @Test
    void longerAndShorterEpcsKeepTheirLength() throws Exception {
        assertThat(LlrpTagReports.toTagRead(roundTrip(epcData("E280689400005012345678901234ABCD", 0x4000)), NOW)
                .orElseThrow().epcHex()).isEqualTo("E280689400005012345678901234ABCD");
        assertThat(LlrpTagReports.toTagRead(roundTrip(epcData("1122334455667788", 0x2000)), NOW)
                .orElseThrow().epcHex()).isEqualTo("1122334455667788");
    }

    @Test
    void thePcWordCutsBitsBeyondTheEpcLength() throws Exception {
        // PC 0x3000: 6 words = 96 bits; the reader sent a word of padding after them
        TagRead t = LlrpTagReports.toTagRead(roundTrip(epcData("3005FB63AC1F3681EC8804680000", 0x3000)), NOW).orElseThrow();
        assertThat(t.epcHex()).isEqualTo("3005FB63AC1F3681EC880468");
    }

    @Test
    void aPcWordReadAlongWithA96BitEpcIsDropped() throws Exception {
        TagRead t = LlrpTagReports.toTagRead(roundTrip(epcData("30003005FB63AC1F3681EC880468", null)), NOW).orElseThrow();
        assertThat(t.epcHex()).isEqualTo("3005FB63AC1F3681EC880468");
        // other lengths are never guessed at
        assertThat(LlrpTagReports.epcHex(new byte[]{0x30, 0x00, 0x11, 0x22}, 32, null)).isEqualTo("30001122");
    }

    @Test
    void bitsThatAreNotWholeBytesArePaddedWithZeros() {
        assertThat(LlrpTagReports.epcHex(new byte[]{(byte) 0xAB, (byte) 0xF0}, 12, null)).isEqualTo("ABF0");
    }

    @Test
    void aReportWithoutEpcGivesNothing() throws Exception {
        assertThat(LlrpTagReports.toTagRead(new TagReportData(), NOW)).isEmpty();
        assertThat(LlrpTagReports.toTagRead(roundTrip(epcData("", null)), NOW)).isEmpty();
    }
}

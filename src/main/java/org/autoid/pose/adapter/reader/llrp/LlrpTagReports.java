package org.autoid.pose.adapter.reader.llrp;

import org.autoid.pose.adapter.reader.TagRead;
import org.llrp.ltk.generated.interfaces.AirProtocolTagData;
import org.llrp.ltk.generated.interfaces.EPCParameter;
import org.llrp.ltk.generated.parameters.C1G2_PC;
import org.llrp.ltk.generated.parameters.EPCData;
import org.llrp.ltk.generated.parameters.EPC_96;
import org.llrp.ltk.generated.parameters.TagReportData;
import org.llrp.ltk.types.LLRPBitList;

import java.time.Instant;
import java.util.Optional;
import java.util.OptionalInt;

/**
 * {@code TagReportData} → {@link TagRead}: the EPC bits as hex (any header, any length),
 * {@code AntennaID}, {@code PeakRSSI} (dBm) and {@code LastSeenTimestampUTC} (else
 * {@code FirstSeenTimestampUTC}, else when the report arrived). Pure.
 *
 * <p>PC bits (Gen2 §6.3.2.1.2.2): the top five bits of the PC word give the EPC's length in
 * 16-bit words. With a {@code C1G2_PC} parameter, EPC bits beyond that length are dropped.
 * Without one, a 112-bit EPC whose first word announces 6 words is the PC word read along with
 * a 96-bit EPC ({@code 3000} + 24 hex digits) and loses that word.
 */
public final class LlrpTagReports {
    private LlrpTagReports() {}

    /** Empty when the report has no EPC bits at all (nothing to key a tag by). */
    public static Optional<TagRead> toTagRead(TagReportData d, Instant received) {
        Integer pc = null;
        if (d.getAirProtocolTagDataList() != null) {
            for (AirProtocolTagData a : d.getAirProtocolTagDataList()) {
                if (a instanceof C1G2_PC p && p.getPC_Bits() != null) pc = p.getPC_Bits().intValue();
            }
        }
        byte[] bits = epcBits(d.getEPCParameter());
        if (bits == null) return Optional.empty();
        String hex = epcHex(bits, bitLength(d.getEPCParameter()), pc);
        if (hex.isEmpty()) return Optional.empty();
        int antenna = d.getAntennaID() == null || d.getAntennaID().getAntennaID() == null ? 0
                : d.getAntennaID().getAntennaID().intValue();
        OptionalInt rssi = d.getPeakRSSI() == null || d.getPeakRSSI().getPeakRSSI() == null ? OptionalInt.empty()
                : OptionalInt.of(d.getPeakRSSI().getPeakRSSI().intValue());
        Instant time = received;
        if (d.getLastSeenTimestampUTC() != null && d.getLastSeenTimestampUTC().getMicroseconds() != null) {
            time = micros(d.getLastSeenTimestampUTC().getMicroseconds().toLong());
        } else if (d.getFirstSeenTimestampUTC() != null && d.getFirstSeenTimestampUTC().getMicroseconds() != null) {
            time = micros(d.getFirstSeenTimestampUTC().getMicroseconds().toLong());
        }
        return Optional.of(new TagRead(hex, antenna, time, rssi));
    }

    private static Instant micros(long us) {
        return Instant.ofEpochSecond(Math.floorDiv(us, 1_000_000L), Math.floorMod(us, 1_000_000L) * 1000L);
    }

    /** The EPC bits packed into bytes, most significant first; null when there is no EPC parameter. */
    static byte[] epcBits(EPCParameter p) {
        if (p instanceof EPC_96 e && e.getEPC() != null) {
            LLRPBitList b = e.getEPC().encodeBinary();
            return pack(b, 0, 96);
        }
        if (p instanceof EPCData e && e.getEPC() != null) {
            int n = e.getEPC().size();
            LLRPBitList b = e.getEPC().encodeBinary(); // 16-bit bit count, then the bits
            return pack(b, 16, n);
        }
        return null;
    }

    static int bitLength(EPCParameter p) {
        if (p instanceof EPC_96) return 96;
        if (p instanceof EPCData e && e.getEPC() != null) return e.getEPC().size();
        return 0;
    }

    private static byte[] pack(LLRPBitList b, int from, int n) {
        byte[] out = new byte[(n + 7) / 8];
        for (int i = 0; i < n && from + i < b.length(); i++) {
            if (b.get(from + i)) out[i / 8] |= (byte) (0x80 >>> (i % 8));
        }
        return out;
    }

    /**
     * The hex of an EPC of {@code bitCount} bits (padded with zero bits to whole bytes), cut to
     * the length its PC word announces. Pure.
     */
    public static String epcHex(byte[] bits, int bitCount, Integer pcBits) {
        int n = Math.min(bitCount, bits.length * 8);
        int start = 0;
        if (pcBits != null) {
            int words = (pcBits >>> 11) & 0x1F;
            if (words * 16 < n) n = words * 16;
        } else if (n == 112) {
            // only the common case: PC + 96-bit EPC; other lengths are taken as they come
            int first = ((bits[0] & 0xFF) << 8) | (bits[1] & 0xFF);
            if (((first >>> 11) & 0x1F) == 6) start = 16;
        }
        int bytes = (n - start + 7) / 8;
        StringBuilder sb = new StringBuilder(bytes * 2);
        for (int i = 0; i < bytes; i++) {
            int v = 0;
            for (int k = 0; k < 8; k++) {
                int bit = start + i * 8 + k;
                if (bit < n && (bits[bit / 8] & (0x80 >>> (bit % 8))) != 0) v |= 0x80 >>> k;
            }
            sb.append(Character.toUpperCase(Character.forDigit(v >>> 4, 16)))
              .append(Character.toUpperCase(Character.forDigit(v & 0xF, 16)));
        }
        return sb.toString();
    }
}

package org.autoid.pose.core.autoid;

import java.math.BigInteger;
import java.util.ArrayList;
import java.util.List;

/**
 * The 96 bits of an EPC cut into the fields the GS1 Tag Data Standard lays out (TDS §14.5: GID-96
 * table 14-8, SGTIN-96 table 14-3, SSCC-96 table 14-6), most significant bit first, each with its
 * TDS name, its bits and the value it encodes. For the teaching view (the window's Auto-ID tab).
 */
public final class EpcBitLayout {
    /** One field: bits {@code [offset, offset + length)} of the 96, read as {@code value}. */
    public record Field(String name, int offset, int length, String bits, String value) {}

    private EpcBitLayout() {}

    public static List<Field> of(Epc epc) {
        String bits = bits(epc.toHex());
        List<Field> out = new ArrayList<>();
        Cursor c = new Cursor(bits, out);
        c.field("header", 8, "0x" + epc.toHex().substring(0, 2) + " (" + epc.scheme().name().replace('_', '-') + ")");
        if (epc instanceof Gid96 g) {
            c.field("general manager number", 28, Long.toString(g.generalManager()));
            c.field("object class", 24, Long.toString(g.objectClass()));
            c.field("serial number", 36, Long.toString(g.serial()));
        } else if (epc instanceof Sgtin96 s) {
            int p = s.partition();
            c.field("filter", 3, Integer.toString(s.filter()));
            c.field("partition", 3, p + " (company prefix " + s.companyPrefix().length() + " digits)");
            c.field("company prefix", EpcPartition.SGTIN.prefixBits(p), s.companyPrefix());
            c.field("item reference", EpcPartition.SGTIN.otherBits(p), s.itemReference());
            c.field("serial number", 38, Long.toString(s.serial()));
        } else if (epc instanceof Sscc96 s) {
            int p = s.partition();
            c.field("filter", 3, Integer.toString(s.filter()));
            c.field("partition", 3, p + " (company prefix " + s.companyPrefix().length() + " digits)");
            c.field("company prefix", EpcPartition.SSCC.prefixBits(p), s.companyPrefix());
            c.field("serial reference", EpcPartition.SSCC.otherBits(p), s.serialReference());
            c.field("reserved", Sscc96.RESERVED_BITS, "0");
        }
        if (c.position != Bits96.SIZE) throw new IllegalStateException("layout covers " + c.position + " of 96 bits");
        return List.copyOf(out);
    }

    /** The hex digits as a string of '0'/'1', four bits a digit. */
    static String bits(String hex) {
        String b = new BigInteger(hex, 16).toString(2);
        return "0".repeat(hex.length() * 4 - b.length()) + b;
    }

    private static final class Cursor {
        final String bits;
        final List<Field> out;
        int position;

        Cursor(String bits, List<Field> out) {
            this.bits = bits;
            this.out = out;
        }

        void field(String name, int length, String value) {
            out.add(new Field(name, position, length, bits.substring(position, position + length), value));
            position += length;
        }
    }
}

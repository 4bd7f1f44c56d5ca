package org.autoid.pose.core.autoid;

import java.math.BigInteger;
import java.util.Locale;

/** Decodes the 96-bit binary encodings (TDS §14.5) from hex. */
final class EpcBinary {
    private EpcBinary() {}

    static Epc decode(String text) {
        if (text == null) throw new EpcFormatException("no EPC hex given", "null");
        String hex = text.trim();
        // BRI READ prints an EPC as 'H' + hex (BRI Programmer Reference, autoid.md).
        if (hex.length() == 25 && (hex.charAt(0) == 'H' || hex.charAt(0) == 'h')) hex = hex.substring(1);
        if (!hex.chars().allMatch(c -> Character.digit(c, 16) >= 0) || hex.isEmpty()) {
            throw new EpcFormatException("EPC hex contains a non-hex character (expected 24 hex digits, H + 24 hex digits, or an urn:epc: URI)", text);
        }
        if (hex.length() != 24) {
            throw new EpcFormatException("EPC hex must have 24 hex digits (96 bits), has " + hex.length(), text);
        }
        Bits96 bits = Bits96.reader(new BigInteger(hex, 16));
        int header = (int) bits.next(8);
        EpcScheme scheme = EpcScheme.byHeader(header).orElseThrow(() -> new EpcFormatException(
                String.format(Locale.ROOT, "unknown EPC header 0x%02X (supported: GID-96 0x35, SGTIN-96 0x30, SSCC-96 0x31)", header), text));
        try {
            return switch (scheme) {
                case GID_96 -> new Gid96(bits.next(Gid96.MANAGER_BITS), bits.next(Gid96.CLASS_BITS), bits.next(Gid96.SERIAL_BITS));
                case SGTIN_96 -> decodeSgtin(bits);
                case SSCC_96 -> decodeSscc(bits);
            };
        } catch (EpcFormatException e) {
            throw e;
        } catch (IllegalArgumentException e) {
            throw new EpcFormatException(scheme.tagName().toUpperCase(Locale.ROOT) + ": " + e.getMessage(), text);
        }
    }

    private static Epc decodeSgtin(Bits96 bits) {
        int filter = (int) bits.next(3);
        int p = partition(bits);
        EpcPartition t = EpcPartition.SGTIN;
        String prefix = EpcFields.padded("company prefix", bits.next(t.prefixBits(p)), t.prefixDigits(p));
        String item = EpcFields.padded("item reference", bits.next(t.otherBits(p)), t.otherDigits(p));
        return new Sgtin96(filter, prefix, item, bits.next(Sgtin96.SERIAL_BITS));
    }

    private static Epc decodeSscc(Bits96 bits) {
        int filter = (int) bits.next(3);
        int p = partition(bits);
        EpcPartition t = EpcPartition.SSCC;
        String prefix = EpcFields.padded("company prefix", bits.next(t.prefixBits(p)), t.prefixDigits(p));
        String serialRef = EpcFields.padded("serial reference", bits.next(t.otherBits(p)), t.otherDigits(p));
        long reserved = bits.next(Sscc96.RESERVED_BITS);
        if (reserved != 0) throw new IllegalArgumentException("the 24 reserved bits must be zero, are 0x" + Long.toHexString(reserved));
        return new Sscc96(filter, prefix, serialRef);
    }

    private static int partition(Bits96 bits) {
        int p = (int) bits.next(3);
        if (p > 6) throw new IllegalArgumentException("partition value " + p + " is not defined (0..6)");
        return p;
    }
}

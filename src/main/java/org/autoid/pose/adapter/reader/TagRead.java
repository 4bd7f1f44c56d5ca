package org.autoid.pose.adapter.reader;

import java.time.Instant;
import java.util.Locale;
import java.util.Objects;

/**
 * One EPC seen by the reader: the EPC as the reader printed it (hex after BRI's {@code H}
 * prefix, upper case), the antenna that saw it (0 when the reply did not say) and when.
 * Deliberately not the core {@code Epc} type: the driver only transports the bits; decoding
 * them is the station's job.
 */
public record TagRead(String epcHex, int antenna, Instant time) {

    public TagRead {
        Objects.requireNonNull(epcHex, "epcHex");
        Objects.requireNonNull(time, "time");
        epcHex = normalize(epcHex);
        if (antenna < 0) throw new IllegalArgumentException("antenna must be >= 0: " + antenna);
    }

    /** True for the usual 96-bit EPC (24 hex digits). */
    public boolean is96Bit() {
        return epcHex.length() == 24;
    }

    /**
     * Validates and upper-cases an EPC hex string: hex digits only, even and non-zero length
     * (EPCs are whole bytes; 96 bits = 24 digits is the common case). A leading {@code H} (BRI's
     * hex prefix) is accepted and removed.
     */
    public static String normalize(String hex) {
        String h = hex.strip();
        if (h.startsWith("H") || h.startsWith("h")) h = h.substring(1);
        if (h.isEmpty() || h.length() % 2 != 0 || h.length() > 128) {
            throw new IllegalArgumentException("EPC hex must have an even length of 2..128 digits: '" + hex + "'");
        }
        for (int i = 0; i < h.length(); i++) {
            if (Character.digit(h.charAt(i), 16) < 0) {
                throw new IllegalArgumentException("EPC hex has a non-hex character: '" + hex + "'");
            }
        }
        return h.toUpperCase(Locale.ROOT);
    }

    public static boolean isValidHex(String hex) {
        try {
            normalize(hex);
            return true;
        } catch (IllegalArgumentException e) {
            return false;
        }
    }
}

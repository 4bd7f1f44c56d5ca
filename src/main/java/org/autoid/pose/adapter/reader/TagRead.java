package org.autoid.pose.adapter.reader;

import java.time.Instant;
import java.util.Locale;
import java.util.Objects;
import java.util.OptionalInt;

/**
 * One EPC seen by the reader: the EPC as the reader reported it (hex after BRI's {@code H}
 * prefix, or LLRP's EPC bits; upper case, any length of whole bytes, any header), the antenna
 * that saw it (0 when the reply did not say), when, and the peak RSSI in dBm where the reader
 * reports one (LLRP {@code PeakRSSI}; BRI does not). Deliberately not the core {@code Epc}
 * type: the driver only transports the bits; decoding them is the station's job.
 */
public record TagRead(String epcHex, int antenna, Instant time, OptionalInt peakRssi) {

    public TagRead {
        Objects.requireNonNull(epcHex, "epcHex");
        Objects.requireNonNull(time, "time");
        Objects.requireNonNull(peakRssi, "peakRssi");
        epcHex = normalize(epcHex);
        if (antenna < 0) throw new IllegalArgumentException("antenna must be >= 0: " + antenna);
    }

    /** A read without RSSI (BRI). */
    public TagRead(String epcHex, int antenna, Instant time) {
        this(epcHex, antenna, time, OptionalInt.empty());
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

package org.autoid.pose.core.autoid;

/** Field checks shared by the EPC records; they throw IllegalArgumentException naming the field. */
final class EpcFields {
    private EpcFields() {}

    static void checkRange(String field, long value, int bits) {
        if (value < 0 || value >= (1L << bits)) {
            throw new IllegalArgumentException(field + " " + value + " out of range 0.." + ((1L << bits) - 1)
                    + " (" + bits + " bits)");
        }
    }

    static void checkFilter(int filter) {
        if (filter < 0 || filter > 7) throw new IllegalArgumentException("filter value " + filter + " out of range 0..7");
    }

    static void checkDigitString(String field, String digits) {
        if (digits == null || digits.isEmpty() || !digits.chars().allMatch(c -> c >= '0' && c <= '9')) {
            throw new IllegalArgumentException(field + " must be decimal digits, was '" + digits + "'");
        }
    }

    static void checkDigits(String field, String digits, int count) {
        checkDigitString(field, digits);
        if (digits.length() != count) {
            throw new IllegalArgumentException(field + " must have " + count + " digits for this company prefix length, has "
                    + digits.length() + " (" + digits + ")");
        }
    }

    /** A value decoded from bits as a digit string of exactly {@code digits} digits (leading zeros kept). */
    static String padded(String field, long value, int digits) {
        String s = Long.toString(value);
        if (s.length() > digits) {
            throw new IllegalArgumentException(field + " " + value + " has more than the " + digits
                    + " digits the partition allows");
        }
        return "0".repeat(digits - s.length()) + s;
    }
}

package org.autoid.pose.core.autoid;

import java.math.BigInteger;

/** 96 bits read and written as fields from the most significant bit on (TDS §14 layouts). */
final class Bits96 {
    static final int SIZE = 96;
    private final BigInteger value;
    private int position;

    private Bits96(BigInteger value) { this.value = value; }

    static Bits96 reader(BigInteger value) { return new Bits96(value); }

    /** The next {@code width} bits as an unsigned number. */
    long next(int width) {
        int shift = SIZE - position - width;
        position += width;
        return value.shiftRight(shift).and(BigInteger.ONE.shiftLeft(width).subtract(BigInteger.ONE)).longValueExact();
    }

    /** Builds 96 bits from fields; the caller guarantees each value fits its width. */
    static final class Writer {
        private BigInteger value = BigInteger.ZERO;
        private int position;

        Writer put(long field, int width) {
            if (field < 0 || (width < 63 && field >= (1L << width))) {
                throw new IllegalStateException(field + " does not fit " + width + " bits");
            }
            value = value.shiftLeft(width).or(BigInteger.valueOf(field));
            position += width;
            return this;
        }

        String hex() {
            if (position != SIZE) throw new IllegalStateException("wrote " + position + " bits, not 96");
            String h = value.toString(16).toUpperCase(java.util.Locale.ROOT);
            return "0".repeat(SIZE / 4 - h.length()) + h;
        }
    }
}

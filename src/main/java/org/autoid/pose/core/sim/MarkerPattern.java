package org.autoid.pose.core.sim;

import org.autoid.pose.core.geometry.Side;

/**
 * The printed pattern of marker.md, in marker units (modules), origin at the marker centre:
 * outer rectangle 7u × 3u, a light frame band around the window {@code |x| ≤ 2.5, |y| ≤ 0.5},
 * five 1u cells in the window, cell i centred at (-2 + i, 0); start cell light, stop cell dark,
 * cells 1..3 the side number in binary, most significant bit first. A light cell is bit 1.
 */
public final class MarkerPattern {
    private MarkerPattern() {}

    /** Outside the 7u × 3u outer rectangle: the face colour (quiet zone). */
    public static final int OUTSIDE = 0;
    /** Light print (frame band or a 1-cell). */
    public static final int LIGHT = 1;
    /** Dark print (a 0-cell, including the stop cell). */
    public static final int DARK = 2;

    public static final double HALF_LENGTH = 3.5, HALF_WIDTH = 1.5;

    /** The five cell bits (start, three side bits MSB first, stop) for a side number 1..6. */
    public static boolean[] bits(int side) {
        if (side < 1 || side > 6) throw new IllegalArgumentException("no side " + side);
        return new boolean[] {true, (side & 4) != 0, (side & 2) != 0, (side & 1) != 0, false};
    }

    public static boolean[] bits(Side side) { return bits(side.number); }

    /** The five bits packed, cell 0 in bit 4: e.g. side 1 = 0b10010. */
    public static int code(int side) {
        boolean[] b = bits(side);
        int c = 0;
        for (boolean v : b) c = (c << 1) | (v ? 1 : 0);
        return c;
    }

    /**
     * Class of marker point (x, y) in modules for the marker whose packed cell code is {@code code}
     * (see {@link #code}). Boundaries are half-open toward +x/+y; they have measure zero.
     */
    public static int classify(double x, double y, int code) {
        double ax = Math.abs(x), ay = Math.abs(y);
        if (ax > HALF_LENGTH || ay > HALF_WIDTH) return OUTSIDE;
        if (ax > 2.5 || ay > 0.5) return LIGHT;
        int cell = (int) Math.floor(x + 2.5);
        if (cell < 0) cell = 0; else if (cell > 4) cell = 4;
        return ((code >> (4 - cell)) & 1) != 0 ? LIGHT : DARK;
    }
}

package org.autoid.pose.core.print;

import org.autoid.pose.core.sim.MarkerPattern;

/**
 * Draws one side marker of marker.md into a {@link Drawing}: the 7u × 3u outer rectangle in the
 * marker colour (the frame), the 5u × 1u window in the other colour, and the light (bit 1) cells
 * over it. Only page-axis-aligned orientations occur (nets and sheets are axis-aligned), given by
 * the page direction of the marker's x axis (its reading direction, start cell → stop cell).
 */
public final class MarkerArt {
    private MarkerArt() {}

    public static final double LIGHT = 1.0, DARK = 0.0;

    /** Page direction (y down) of a marker's x axis. */
    public enum Dir {
        RIGHT(1, 0), UP(0, -1), LEFT(-1, 0), DOWN(0, 1);
        public final int dx, dy;
        Dir(int dx, int dy) { this.dx = dx; this.dy = dy; }
    }

    /**
     * @param cx         marker centre on the page, mm (y down)
     * @param moduleMm   u in mm
     * @param axis       page direction of the marker's x axis
     * @param lightPrint true: the marker's "light" is white (light marker on a dark face); false: inverted
     */
    public static void draw(Drawing d, int side, double cx, double cy, double moduleMm, Dir axis, boolean lightPrint) {
        double lit = lightPrint ? LIGHT : DARK, unlit = lightPrint ? DARK : LIGHT;
        boolean horizontal = axis.dx != 0;
        // Outer rectangle 7u × 3u (the light frame band), window 5u × 1u, then the light cells.
        box(d, cx, cy, 7 * moduleMm, 3 * moduleMm, horizontal, lit, "marker", side);
        box(d, cx, cy, 5 * moduleMm, moduleMm, horizontal, unlit, "window", side);
        boolean[] bits = MarkerPattern.bits(side);
        for (int i = 0; i < 5; i++) {
            if (!bits[i]) continue;
            double along = (-2 + i) * moduleMm; // cell centre along the marker's x axis
            box(d, cx + axis.dx * along, cy + axis.dy * along, moduleMm, moduleMm, horizontal, lit, "cell" + i, side);
        }
    }

    /** Axis-aligned rectangle of size (along × across) the marker axis, centred at (cx, cy). */
    private static void box(Drawing d, double cx, double cy, double along, double across, boolean horizontal, double grey, String role, int side) {
        double w = horizontal ? along : across, h = horizontal ? across : along;
        d.rect(cx - w / 2, cy - h / 2, w, h, grey, role, side);
    }
}

package org.autoid.pose.core.print;

import java.util.Locale;

/** A paper size in millimetres (portrait) and the margin the layouts keep clear for the printer. */
public enum PageSize {
    LETTER(215.9, 279.4), A4(210.0, 297.0);

    /** Margin kept free of print on every edge (most printers leave the outer 3-5 mm blank). */
    public static final double MARGIN_MM = 5.0;

    public final double widthMm, heightMm;

    PageSize(double w, double h) { widthMm = w; heightMm = h; }

    public String label() { return name().toLowerCase(Locale.ROOT); }

    public static PageSize parse(String s) {
        return switch (s.toLowerCase(Locale.ROOT)) {
            case "letter" -> LETTER;
            case "a4" -> A4;
            default -> throw new IllegalArgumentException("unknown page '" + s + "' (letter or a4)");
        };
    }
}

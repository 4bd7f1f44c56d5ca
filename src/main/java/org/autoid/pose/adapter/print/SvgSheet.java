package org.autoid.pose.adapter.print;

import org.autoid.pose.adapter.files.AtomicFiles;
import org.autoid.pose.core.print.Drawing;

import java.io.IOException;
import java.nio.file.Path;
import java.util.Locale;

/**
 * A {@link Drawing} as SVG 1.1 whose user unit is the millimetre: {@code width="215.9mm"} with a
 * {@code viewBox} of the same numbers, so every coordinate in the file is in mm. Rectangles carry
 * their role ({@code class}) and side ({@code data-side}); marker parts are {@code marker},
 * {@code window}, {@code cell0..cell4}; faces are {@code face}; cut lines {@code cut}, fold lines {@code fold}.
 */
public final class SvgSheet {
    private SvgSheet() {}

    public static String toSvg(Drawing d) {
        StringBuilder sb = new StringBuilder();
        double w = d.page().widthMm, h = d.page().heightMm;
        sb.append("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
        sb.append(String.format(Locale.ROOT, "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"%smm\" height=\"%smm\" viewBox=\"0 0 %s %s\">\n",
                n(w), n(h), n(w), n(h)));
        sb.append("<title>").append(esc(d.title())).append("</title>\n");
        sb.append("<rect class=\"page\" x=\"0\" y=\"0\" width=\"").append(n(w)).append("\" height=\"").append(n(h)).append("\" fill=\"#ffffff\"/>\n");
        for (Drawing.Rect r : d.rects())
            sb.append(String.format(Locale.ROOT, "<rect class=\"%s\" data-side=\"%d\" x=\"%s\" y=\"%s\" width=\"%s\" height=\"%s\" fill=\"%s\"/>\n",
                    r.role(), r.side(), n(r.x()), n(r.y()), n(r.w()), n(r.h()), grey(r.grey())));
        for (Drawing.Line l : d.lines()) {
            boolean fold = l.kind() == Drawing.LineKind.FOLD;
            sb.append(String.format(Locale.ROOT, "<line class=\"%s\" x1=\"%s\" y1=\"%s\" x2=\"%s\" y2=\"%s\" stroke=\"#808080\" stroke-width=\"0.25\"%s/>\n",
                    fold ? "fold" : "cut", n(l.x1()), n(l.y1()), n(l.x2()), n(l.y2()), fold ? " stroke-dasharray=\"2 1.5\"" : ""));
        }
        for (Drawing.Text t : d.texts())
            sb.append(String.format(Locale.ROOT, "<text x=\"%s\" y=\"%s\" font-family=\"Helvetica, Arial, sans-serif\" font-size=\"%s\" fill=\"%s\">%s</text>\n",
                    n(t.x()), n(t.y()), n(t.sizeMm()), grey(t.grey()), esc(t.text())));
        sb.append("</svg>\n");
        return sb.toString();
    }

    public static void write(Drawing d, Path file) throws IOException { AtomicFiles.writeString(file, toSvg(d)); }

    /** Up to 6 decimals (nanometres): exact enough that parsing returns the drawing's numbers. */
    static String n(double v) {
        String s = String.format(Locale.ROOT, "%.6f", v);
        s = s.contains(".") ? s.replaceAll("0+$", "").replaceAll("\\.$", "") : s;
        return s.equals("-0") ? "0" : s;
    }

    static String grey(double g) {
        int v = (int) Math.round(Math.max(0, Math.min(1, g)) * 255);
        return String.format(Locale.ROOT, "#%02x%02x%02x", v, v, v);
    }

    static String esc(String s) { return s.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;"); }
}

package org.autoid.pose.core.print;

import org.autoid.pose.core.geometry.BoxDimensions;
import org.autoid.pose.core.geometry.Side;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

/**
 * The cut-out net of a box carrying its six side markers (marker.md), at true scale.
 *
 * <p>The net is the cross: the top face (side 1, L × W) in the middle; the back (side 4, L × H) above
 * it, the front (side 3, L × H) below it and the bottom (side 2, L × W) below the front; the left
 * (side 5, H × W) and right (side 6, H × W) faces beside the top. Printed side out, every face folds
 * away from the viewer along its fold line. Seen from outside each face, as printed:
 * <ul>
 *   <li>top: page right = +x, page up = +y; front: right = +x, up = +z; back: right = +x, up = −z;
 *       bottom: right = +x, up = −y — so sides 1–4, whose marker x axis is +x, read left to right;</li>
 *   <li>left: right = +z, up = +y; right: right = −z, up = +y — sides 5 and 6, whose marker x axis is
 *       +y, read bottom to top (start cell at the bottom).</li>
 * </ul>
 * (Each mapping is right-handed with the face's outward normal toward the viewer.) When the net fits
 * the page only turned by 90°, the whole drawing is turned counter-clockwise, which changes nothing
 * on the folded box.
 */
public final class BoxNet {
    private BoxNet() {}

    /** Space below the net for the title, the legend and the scale bar. */
    public static final double FOOTER_MM = 16.0;

    /** A face of the net in net coordinates (mm, x right, y up, origin at the top face's centre). */
    record Face(Side side, double x0, double y0, double x1, double y1, boolean axisUp) {}

    static List<Face> faces(double l, double w, double h) {
        List<Face> f = new ArrayList<>();
        f.add(new Face(Side.TOP, -l / 2, -w / 2, l / 2, w / 2, false));
        f.add(new Face(Side.BACK, -l / 2, w / 2, l / 2, w / 2 + h, false));
        f.add(new Face(Side.FRONT, -l / 2, -w / 2 - h, l / 2, -w / 2, false));
        f.add(new Face(Side.BOTTOM, -l / 2, -w / 2 - h - w, l / 2, -w / 2 - h, false));
        f.add(new Face(Side.LEFT, -l / 2 - h, -w / 2, -l / 2, w / 2, true));
        f.add(new Face(Side.RIGHT, l / 2, -w / 2, l / 2 + h, w / 2, true));
        return f;
    }

    /** The largest module whose marker and 1u quiet zone fit every face with marker.md's axes: min over sides of min(along / 9, across / 5). */
    public static double largestModule(BoxDimensions box) {
        double m = Double.MAX_VALUE;
        for (Side s : Side.values()) {
            double[] e = s.faceEdges(box);
            m = Math.min(m, Math.min(e[0] / 9, e[1] / 5));
        }
        return m;
    }

    /** The net's size in mm (width, height), unturned. */
    public static double[] size(BoxDimensions box) {
        double l = box.length() * 1000, w = box.width() * 1000, h = box.height() * 1000;
        return new double[] {l + 2 * h, 2 * w + 2 * h};
    }

    /**
     * Lays the net out on the page.
     *
     * @param lightPrint true: light markers on dark faces (the paper's polarity); false: dark markers on light faces
     * @throws PrintRefusal when the net does not fit the page, saying by how much
     */
    public static Drawing draw(BoxDimensions box, PageSize page, boolean lightPrint) {
        double l = box.length() * 1000, w = box.width() * 1000, h = box.height() * 1000, u = box.module() * 1000;
        double fitsAll = largestModule(box);
        for (Side s : Side.values()) {
            double[] e = s.faceEdges(box);
            if (9 * box.module() > e[0] + 1e-12 || 5 * box.module() > e[1] + 1e-12)
                throw new PrintRefusal(PrintRefusal.Reason.MODULE_TOO_LARGE_FOR_FACE, String.format(Locale.ROOT,
                        "a module of %.3f mm does not fit side %d's face with its 1-module quiet zone: the marker needs %.1f mm along its axis"
                                + " (marker.md's table) and %.1f mm across, the face has %.1f × %.1f mm. (The default rule assumes each marker along its"
                                + " face's longer edge, which the table's fixed axes do not always give.) State a Module of at most %.3f mm in the PML,"
                                + " or print single markers",
                        u, s.number, 9 * u, 5 * u, e[0] * 1000, e[1] * 1000, fitsAll * 1000));
        }
        double[] sz = size(box);
        double availW = page.widthMm - 2 * PageSize.MARGIN_MM, availH = page.heightMm - 2 * PageSize.MARGIN_MM - FOOTER_MM;
        boolean turned;
        if (sz[0] <= availW + 1e-9 && sz[1] <= availH + 1e-9) turned = false;
        else if (sz[1] <= availW + 1e-9 && sz[0] <= availH + 1e-9) turned = true;
        else throw new PrintRefusal(PrintRefusal.Reason.NET_TOO_LARGE_FOR_PAGE, String.format(Locale.ROOT,
                "the net of a %.1f × %.1f × %.1f mm box does not fit a %s page: it is %.1f × %.1f mm, the page has %.1f × %.1f mm inside its %.0f mm margins"
                        + " (less %.0f mm for the legend), in either orientation: use a larger page, or print the sides one by one",
                l, w, h, page.label(), sz[0], sz[1], availW, page.heightMm - 2 * PageSize.MARGIN_MM, PageSize.MARGIN_MM, FOOTER_MM));
        double netW = turned ? sz[1] : sz[0], netH = turned ? sz[0] : sz[1];
        // Page position of the net's bounding box: centred across, at the top margin.
        double left = (page.widthMm - netW) / 2, top = PageSize.MARGIN_MM;
        // Net coordinates (x right, y up; top face centred at 0) of the bounding box's top-left corner.
        double nx0 = -l / 2 - h, ny1 = w / 2 + h;
        Drawing d = new Drawing(page);
        double face = lightPrint ? MarkerArt.DARK : MarkerArt.LIGHT;
        List<Face> faces = faces(l, w, h);
        List<double[]> pageRects = new ArrayList<>();
        for (Face f : faces) {
            // Net → page: unturned (x, y) ↦ (left + x - nx0, top + ny1 - y); turned (ccw 90°): (x, y) ↦ (-y, x) first.
            double[] a = toPage(f.x0, f.y0, turned, left, top, nx0, ny1, l, w, h), b = toPage(f.x1, f.y1, turned, left, top, nx0, ny1, l, w, h);
            double px = Math.min(a[0], b[0]), py = Math.min(a[1], b[1]), pw = Math.abs(a[0] - b[0]), ph = Math.abs(a[1] - b[1]);
            pageRects.add(new double[] {px, py, pw, ph});
            d.rect(px, py, pw, ph, face, "face", f.side.number);
            MarkerArt.Dir dir = f.axisUp ? MarkerArt.Dir.UP : MarkerArt.Dir.RIGHT;
            if (turned) dir = f.axisUp ? MarkerArt.Dir.LEFT : MarkerArt.Dir.UP;
            double cx = px + pw / 2, cy = py + ph / 2;
            MarkerArt.draw(d, f.side.number, cx, cy, u, dir, lightPrint);
            label(d, f.side, px, py, pw, ph, u, dir, lightPrint);
        }
        lines(d, pageRects);
        double footTop = top + netH + 4;
        footer(d, String.format(Locale.ROOT, "Box %.1f x %.1f x %.1f mm, module %.3f mm, %s. Print at 100 %% (actual size).",
                l, w, h, u, lightPrint ? "light markers on dark faces" : "dark markers on light faces"),
                "Net: back above top, front and bottom below it, left and right beside it. Cut the solid lines, fold the dashed ones away from you.",
                footTop);
        d.title(String.format(Locale.ROOT, "Markers for a %.1f x %.1f x %.1f mm box", l, w, h));
        return d;
    }

    private static double[] toPage(double x, double y, boolean turned, double left, double top, double nx0, double ny1,
                                   double l, double w, double h) {
        if (!turned) return new double[] {left + (x - nx0), top + (ny1 - y)};
        // Turned counter-clockwise by 90°: net (x, y) → (−y, x); the turned bounding box starts at
        // x' = −(w/2 + h), y' top = l/2 + h.
        double xr = -y, yr = x;
        return new double[] {left + (xr + (w / 2 + h)), top + ((l / 2 + h) - yr)};
    }

    /** Cut lines on the net's outline, fold lines where two faces meet. */
    private static void lines(Drawing d, List<double[]> rects) {
        for (int i = 0; i < rects.size(); i++) {
            double[] r = rects.get(i);
            double[][] edges = {{r[0], r[1], r[0] + r[2], r[1]}, {r[0] + r[2], r[1], r[0] + r[2], r[1] + r[3]},
                    {r[0], r[1] + r[3], r[0] + r[2], r[1] + r[3]}, {r[0], r[1], r[0], r[1] + r[3]}};
            for (double[] e : edges) {
                boolean shared = false;
                for (int j = 0; j < rects.size() && !shared; j++) if (j != i && onEdge(e, rects.get(j))) shared = true;
                if (shared && j0(i, e, rects)) continue; // each shared edge once
                d.line(e[0], e[1], e[2], e[3], shared ? Drawing.LineKind.FOLD : Drawing.LineKind.CUT);
            }
        }
    }

    /** Whether another face with a lower index already drew this shared edge. */
    private static boolean j0(int i, double[] e, List<double[]> rects) {
        for (int j = 0; j < i; j++) if (onEdge(e, rects.get(j))) return true;
        return false;
    }

    private static boolean onEdge(double[] e, double[] r) {
        double eps = 1e-6;
        double[][] edges = {{r[0], r[1], r[0] + r[2], r[1]}, {r[0] + r[2], r[1], r[0] + r[2], r[1] + r[3]},
                {r[0], r[1] + r[3], r[0] + r[2], r[1] + r[3]}, {r[0], r[1], r[0], r[1] + r[3]}};
        for (double[] f : edges) {
            boolean same = Math.abs(e[0] - f[0]) < eps && Math.abs(e[1] - f[1]) < eps && Math.abs(e[2] - f[2]) < eps && Math.abs(e[3] - f[3]) < eps;
            if (same) return true;
        }
        return false;
    }

    static final String[] NAMES = {"", "top", "bottom", "front", "back", "left", "right"};

    /** "side N name" (or "side N", or "N" where that is too long) in a band of the face outside the marker's 1u quiet zone, when one is wide enough. */
    static void label(Drawing d, Side s, double px, double py, double pw, double ph, double u, MarkerArt.Dir dir, boolean lightPrint) {
        boolean horiz = dir.dx != 0;
        double zoneW = horiz ? 9 * u : 5 * u, zoneH = horiz ? 5 * u : 9 * u;
        double bandV = (ph - zoneH) / 2, bandH = (pw - zoneW) / 2; // free bands above/below, left/right
        double grey = lightPrint ? 0.6 : 0.4;
        for (String text : new String[] {"side " + s.number + " " + NAMES[s.number], "side " + s.number, String.valueOf(s.number)})
            for (double size = 3.5; size >= 2.0; size -= 0.5) {
                double tw = 0.56 * size * text.length(); // Helvetica's mean advance is about 0.56 em
                if (bandV >= size * 1.6 && tw <= pw - 2) { // below the marker's zone, centred in the band
                    d.text(px + (pw - tw) / 2, py + ph - (bandV - size * 0.7) / 2, size, grey, text);
                    return;
                }
                if (bandH >= tw + 2 && ph >= size * 2) { // in the left band, at the bottom
                    d.text(px + (bandH - tw) / 2, py + ph - size, size, grey, text);
                    return;
                }
            }
    }

    static void footer(Drawing d, String line1, String line2, double y) {
        d.text(PageSize.MARGIN_MM, y + 3, 3.0, 0, line1);
        d.text(PageSize.MARGIN_MM, y + 7, 2.6, 0, line2);
        // A 50 mm scale bar to check the print scale with a ruler.
        d.rect(PageSize.MARGIN_MM, y + 9.5, 50, 1.5, 0, "scalebar", 0);
        d.text(PageSize.MARGIN_MM + 52, y + 11, 2.6, 0, "50 mm: measure it to check the scale");
    }

    /** A single side's marker with its 1u quiet zone (a 9u × 5u face-coloured label), centred near the top of the page. */
    public static Drawing single(int side, double moduleMm, PageSize page, boolean lightPrint) {
        Side s = Side.of(side);
        double w = 9 * moduleMm, h = 5 * moduleMm;
        double availW = page.widthMm - 2 * PageSize.MARGIN_MM, availH = page.heightMm - 2 * PageSize.MARGIN_MM - FOOTER_MM;
        boolean turned = false;
        if (w > availW + 1e-9 || h > availH + 1e-9) {
            if (h <= availW + 1e-9 && w <= availH + 1e-9) turned = true;
            else throw new PrintRefusal(PrintRefusal.Reason.MARKER_TOO_LARGE_FOR_PAGE, String.format(Locale.ROOT,
                    "a marker of module %.2f mm with its quiet zone is %.1f × %.1f mm; it does not fit a %s page (%.1f × %.1f mm inside the margins)",
                    moduleMm, w, h, page.label(), availW, availH));
        }
        double pw = turned ? h : w, ph = turned ? w : h;
        double px = (page.widthMm - pw) / 2, py = PageSize.MARGIN_MM;
        Drawing d = new Drawing(page);
        d.rect(px, py, pw, ph, lightPrint ? MarkerArt.DARK : MarkerArt.LIGHT, "face", side);
        MarkerArt.draw(d, side, px + pw / 2, py + ph / 2, moduleMm, turned ? MarkerArt.Dir.UP : MarkerArt.Dir.RIGHT, lightPrint);
        d.line(px, py, px + pw, py, Drawing.LineKind.CUT);
        d.line(px + pw, py, px + pw, py + ph, Drawing.LineKind.CUT);
        d.line(px + pw, py + ph, px, py + ph, Drawing.LineKind.CUT);
        d.line(px, py + ph, px, py, Drawing.LineKind.CUT);
        footer(d, String.format(Locale.ROOT, "Side %d (%s) marker, module %.3f mm, %s, with its 1-module quiet zone. Print at 100 %% (actual size).",
                        side, NAMES[side], moduleMm, lightPrint ? "light on dark" : "dark on light"),
                "Stick it centred on the face, its reading direction (light end to dark end) along the box axis of marker.md's table.",
                py + ph + 4);
        d.title(String.format(Locale.ROOT, "Side %d marker, module %.3f mm", side, moduleMm));
        return d;
    }
}

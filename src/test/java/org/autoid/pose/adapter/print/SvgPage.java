package org.autoid.pose.adapter.print;

import org.w3c.dom.Document;
import org.w3c.dom.Element;
import org.w3c.dom.NodeList;

import javax.xml.parsers.DocumentBuilderFactory;
import java.io.ByteArrayInputStream;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.List;

/**
 * An SVG page read back with the JDK's XML parser, for the exact-scale tests: the page size in mm
 * (from the width attribute and the viewBox: user units must be mm), its rectangles in paint order,
 * and the colour seen at a point (the last rectangle painted over it, white paper elsewhere).
 */
final class SvgPage {
    record R(double x, double y, double w, double h, double grey, String role, int side) {
        double cx() { return x + w / 2; }
        double cy() { return y + h / 2; }
        boolean contains(double px, double py) { return px >= x && px <= x + w && py >= y && py <= y + h; }
    }

    record L(double x1, double y1, double x2, double y2, String kind) {}

    final double widthMm, heightMm;
    final List<R> rects = new ArrayList<>();
    final List<L> lines = new ArrayList<>();

    SvgPage(String svg) throws Exception {
        DocumentBuilderFactory f = DocumentBuilderFactory.newInstance();
        f.setNamespaceAware(true);
        Document doc = f.newDocumentBuilder().parse(new ByteArrayInputStream(svg.getBytes(StandardCharsets.UTF_8)));
        Element root = doc.getDocumentElement();
        String w = root.getAttribute("width"), h = root.getAttribute("height");
        if (!w.endsWith("mm") || !h.endsWith("mm")) throw new AssertionError("page size not in mm: " + w + " × " + h);
        widthMm = Double.parseDouble(w.substring(0, w.length() - 2));
        heightMm = Double.parseDouble(h.substring(0, h.length() - 2));
        String[] vb = root.getAttribute("viewBox").trim().split("\\s+");
        if (Double.parseDouble(vb[0]) != 0 || Double.parseDouble(vb[1]) != 0 || Math.abs(Double.parseDouble(vb[2]) - widthMm) > 1e-9
                || Math.abs(Double.parseDouble(vb[3]) - heightMm) > 1e-9)
            throw new AssertionError("viewBox is not the page in mm: " + root.getAttribute("viewBox"));
        NodeList rs = doc.getElementsByTagNameNS("http://www.w3.org/2000/svg", "rect");
        for (int i = 0; i < rs.getLength(); i++) {
            Element e = (Element) rs.item(i);
            if (e.getAttribute("class").equals("page")) continue;
            String fill = e.getAttribute("fill");
            double grey = Integer.parseInt(fill.substring(1, 3), 16) / 255.0;
            rects.add(new R(d(e, "x"), d(e, "y"), d(e, "width"), d(e, "height"), grey, e.getAttribute("class"),
                    Integer.parseInt(e.getAttribute("data-side"))));
        }
        NodeList ls = doc.getElementsByTagNameNS("http://www.w3.org/2000/svg", "line");
        for (int i = 0; i < ls.getLength(); i++) {
            Element e = (Element) ls.item(i);
            lines.add(new L(d(e, "x1"), d(e, "y1"), d(e, "x2"), d(e, "y2"), e.getAttribute("class")));
        }
    }

    private static double d(Element e, String a) { return Double.parseDouble(e.getAttribute(a)); }

    double greyAt(double x, double y) {
        double g = 1;
        for (R r : rects) if (r.contains(x, y)) g = r.grey;
        return g;
    }

    List<R> role(String role) { return rects.stream().filter(r -> r.role.equals(role)).toList(); }

    /**
     * Reads the marker drawn in rectangle {@code m} by sampling the painted colours (marker.md):
     * the long side is the axis; the light end (marker colour) is the start cell. Returns
     * {side, ax, ay} with (ax, ay) the page direction (y down) of the marker's x axis, or null if unreadable.
     */
    int[] read(R m) {
        boolean horiz = m.w > m.h;
        double u = (horiz ? m.w : m.h) / 7;
        double mark = m.grey;
        int[][] dirs = horiz ? new int[][] {{1, 0}, {-1, 0}} : new int[][] {{0, -1}, {0, 1}};
        for (int[] a : dirs) {
            double c0 = greyAt(m.cx() - 2 * u * a[0], m.cy() - 2 * u * a[1]), c4 = greyAt(m.cx() + 2 * u * a[0], m.cy() + 2 * u * a[1]);
            if (c0 != mark || c4 == mark) continue;
            int side = 0;
            for (int i = 1; i <= 3; i++) side = side * 2 + (greyAt(m.cx() + (i - 2) * u * a[0], m.cy() + (i - 2) * u * a[1]) == mark ? 1 : 0);
            return new int[] {side, a[0], a[1]};
        }
        return null;
    }
}

package org.autoid.pose.core.print;

import java.util.ArrayList;
import java.util.List;

/**
 * A printable page as plain primitives, in millimetres, origin at the page's top-left corner,
 * x to the right, y downward (SVG's convention; the PDF writer flips y). Painted in order, later
 * primitives over earlier ones. Pure data: the SVG and PDF writers only translate it, so the
 * exact-scale tests can check the writers' output against these numbers.
 */
public final class Drawing {
    /** Grey level 0 (black) .. 1 (white). */
    public record Rect(double x, double y, double w, double h, double grey, String role, int side) {}

    public enum LineKind { CUT, FOLD }

    public record Line(double x1, double y1, double x2, double y2, LineKind kind) {}

    /** Text with its baseline starting at (x, y); {@code sizeMm} is the font size. */
    public record Text(double x, double y, double sizeMm, double grey, String text) {}

    private final PageSize page;
    private final List<Rect> rects = new ArrayList<>();
    private final List<Line> lines = new ArrayList<>();
    private final List<Text> texts = new ArrayList<>();
    private String title = "";

    public Drawing(PageSize page) { this.page = page; }

    public PageSize page() { return page; }
    public List<Rect> rects() { return List.copyOf(rects); }
    public List<Line> lines() { return List.copyOf(lines); }
    public List<Text> texts() { return List.copyOf(texts); }
    public String title() { return title; }

    public Drawing title(String t) { title = t; return this; }
    public void rect(double x, double y, double w, double h, double grey, String role, int side) { rects.add(new Rect(x, y, w, h, grey, role, side)); }
    public void line(double x1, double y1, double x2, double y2, LineKind kind) { lines.add(new Line(x1, y1, x2, y2, kind)); }
    public void text(double x, double y, double sizeMm, double grey, String text) { texts.add(new Text(x, y, sizeMm, grey, text)); }
}

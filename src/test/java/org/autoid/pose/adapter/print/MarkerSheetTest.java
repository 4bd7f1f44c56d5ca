package org.autoid.pose.adapter.print;

import org.apache.pdfbox.Loader;
import org.apache.pdfbox.contentstream.PDFGraphicsStreamEngine;
import org.apache.pdfbox.cos.COSName;
import org.apache.pdfbox.pdmodel.PDDocument;
import org.apache.pdfbox.pdmodel.PDPage;
import org.apache.pdfbox.pdmodel.graphics.image.PDImage;
import org.autoid.pose.adapter.image.AwtImages;
import org.autoid.pose.core.calib.CalibrationSheet;
import org.autoid.pose.core.geometry.BoxDimensions;
import org.autoid.pose.core.geometry.Side;
import org.autoid.pose.core.geometry.Vec3;
import org.autoid.pose.core.print.BoxNet;
import org.autoid.pose.core.print.Drawing;
import org.autoid.pose.core.print.PageSize;
import org.autoid.pose.core.print.PrintRefusal;
import org.autoid.pose.core.vision.DetectionResult;
import org.autoid.pose.core.vision.MarkerDetector;
import org.autoid.pose.core.vision.MarkerObservation;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

import java.awt.geom.Point2D;
import java.awt.image.BufferedImage;
import java.nio.file.Path;
import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

/**
 * Marker sheets at true scale, checked by parsing what was written: the SVG through the JDK's XML
 * parser (every length in mm), the PDF through PDFBox (its filled rectangles in points, and a
 * rendering read by the detector). The net is folded in 3-D from the parsed faces and fold lines,
 * independently of how it was laid out, and each marker must end up on its side's face with its
 * reading axis along marker.md's box axis.
 */
class MarkerSheetTest {
    @TempDir Path dir;

    static final BoxDimensions PAPER_BOX = BoxDimensions.of(0.10, 0.05, 0.05);

    @ParameterizedTest(name = "{0} x {1} x {2} m, module {3} (0 = rule), {4}, {5}")
    @CsvSource({
            "0.10, 0.05, 0.05, 0, letter, light",
            "0.10, 0.05, 0.05, 0.005, a4, dark",
            "0.15, 0.04, 0.03, 0, letter, light",   // wider than the page: laid out turned by 90°
            "0.06, 0.08, 0.04, 0, a4, light",       // Width > Length
            "0.04, 0.04, 0.08, 0.004, letter, dark", // tall box, module from the PML
            "0.08, 0.04, 0.05, 0, letter, light"     // narrower than tall: the rule gives 4.44 mm (issue 13, point 8)
    })
    void netFoldsIntoTheBoxWithEveryMarkerOnItsSideAtTrueScale(double l, double w, double h, double module, String page, String pol) throws Exception {
        BoxDimensions box = module > 0 ? new BoxDimensions(l, w, h, module) : BoxDimensions.of(l, w, h);
        boolean light = pol.equals("light");
        SvgPage svg = new SvgPage(SvgSheet.toSvg(BoxNet.draw(box, PageSize.parse(page), light)));
        assertThat(svg.widthMm).isEqualTo(PageSize.parse(page).widthMm);
        assertThat(svg.heightMm).isEqualTo(PageSize.parse(page).heightMm);
        double u = box.module() * 1000;
        List<SvgPage.R> faces = svg.role("face"), markers = svg.role("marker");
        assertThat(faces).hasSize(6);
        assertThat(markers).hasSize(6);
        double faceGrey = light ? 0 : 1, markGrey = light ? 1 : 0;
        // Every face: read its marker from the painted colours; true size, centred, quiet zone.
        Map<SvgPage.R, int[]> read = new HashMap<>();
        for (SvgPage.R f : faces) {
            assertThat(f.grey()).isEqualTo(faceGrey);
            SvgPage.R m = markers.stream().filter(x -> f.contains(x.cx(), x.cy())).findFirst().orElseThrow();
            assertThat(m.grey()).isEqualTo(markGrey);
            assertThat(Math.max(m.w(), m.h())).isCloseTo(7 * u, within(1e-5));
            assertThat(Math.min(m.w(), m.h())).isCloseTo(3 * u, within(1e-5));
            assertThat(m.cx()).isCloseTo(f.cx(), within(1e-5));
            assertThat(m.cy()).isCloseTo(f.cy(), within(1e-5));
            // Quiet zone: at least 1u of face colour all round, probed 0.5u and 0.99u outside.
            assertThat(m.x() - f.x()).isGreaterThanOrEqualTo(u - 1e-6);
            assertThat(m.y() - f.y()).isGreaterThanOrEqualTo(u - 1e-6);
            assertThat(f.x() + f.w() - m.x() - m.w()).isGreaterThanOrEqualTo(u - 1e-6);
            assertThat(f.y() + f.h() - m.y() - m.h()).isGreaterThanOrEqualTo(u - 1e-6);
            for (double d : new double[] {0.5 * u, 0.99 * u})
                for (double t = 0; t <= 1; t += 0.125) {
                    assertThat(svg.greyAt(m.x() + t * m.w(), m.y() - d)).isEqualTo(faceGrey);
                    assertThat(svg.greyAt(m.x() + t * m.w(), m.y() + m.h() + d)).isEqualTo(faceGrey);
                    assertThat(svg.greyAt(m.x() - d, m.y() + t * m.h())).isEqualTo(faceGrey);
                    assertThat(svg.greyAt(m.x() + m.w() + d, m.y() + t * m.h())).isEqualTo(faceGrey);
                }
            int[] r = svg.read(m);
            assertThat(r).as("marker in face %s readable", f).isNotNull();
            assertThat(r[0]).isEqualTo(f.side());
            // The cells are 1u squares (the light ones are drawn as rectangles of their own).
            svg.rects.stream().filter(x -> x.role().startsWith("cell") && m.contains(x.cx(), x.cy()))
                    .forEach(c -> { assertThat(c.w()).isCloseTo(u, within(1e-5)); assertThat(c.h()).isCloseTo(u, within(1e-5)); });
            read.put(f, r);
        }
        assertThat(read.values().stream().map(r -> r[0]).sorted().toList()).containsExactly(1, 2, 3, 4, 5, 6);
        fold(svg, faces, read, box);
    }

    /**
     * Folds the parsed net: the face reading side 1 stays in the plane z = 0, printed side up (+z);
     * every other face turns by 90° about the fold line it shares with the face it is reached from,
     * away from the printed side. Then one rotation takes side 1's normal to +z and its reading
     * axis to +x, and every face must show marker.md's normal, marker axis and size.
     */
    static void fold(SvgPage svg, List<SvgPage.R> faces, Map<SvgPage.R, int[]> read, BoxDimensions box) {
        double l = box.length() * 1000, w = box.width() * 1000, h = box.height() * 1000;
        // Every fold line separates two faces; every shared edge is a fold line.
        List<SvgPage.L> folds = svg.lines.stream().filter(x -> x.kind().equals("fold")).toList();
        assertThat(folds).hasSize(5);
        assertThat(svg.lines.stream().filter(x -> x.kind().equals("cut")).count()).isEqualTo(14);
        SvgPage.R root = faces.stream().filter(f -> read.get(f)[0] == 1).findFirst().orElseThrow();
        Map<SvgPage.R, double[][]> T = new HashMap<>(); // rotation (3×3, rows) and translation, net (x, −y, 0) → 3-D
        T.put(root, new double[][] {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, 0, 0}});
        ArrayDeque<SvgPage.R> queue = new ArrayDeque<>(List.of(root));
        while (!queue.isEmpty()) {
            SvgPage.R p = queue.poll();
            for (SvgPage.R c : faces) {
                if (T.containsKey(c)) continue;
                SvgPage.L hinge = folds.stream().filter(f -> onBoundary(p, f) && onBoundary(c, f)).findFirst().orElse(null);
                if (hinge == null) continue;
                double[] a = {hinge.x1(), -hinge.y1(), 0}, e = norm(new double[] {hinge.x2() - hinge.x1(), -(hinge.y2() - hinge.y1()), 0});
                double[] cc = {c.cx(), -c.cy(), 0};
                double[][] rot = null;
                for (double ang : new double[] {Math.PI / 2, -Math.PI / 2}) {
                    double[][] r = axisAngle(e, ang);
                    double[] moved = add(a, mul(r, sub(cc, a)));
                    if (moved[2] < 0) rot = r; // the child goes behind the printed side
                }
                // T_c(p) = T_p(a + rot (p − a))
                double[][] tp = T.get(p);
                double[][] R = matmul(new double[][] {tp[0], tp[1], tp[2]}, rot);
                double[] t = add(apply(tp, sub(a, mul(rot, a))), new double[] {0, 0, 0});
                T.put(c, new double[][] {R[0], R[1], R[2], t});
                queue.add(c);
            }
        }
        assertThat(T).hasSize(6);
        // Reference rotation from side 1: its normal is +z already; turn its reading axis to +x.
        int[] r1 = read.get(root);
        double ang = Math.atan2(-r1[2], r1[1]);
        double[][] R0 = axisAngle(new double[] {0, 0, 1}, -ang);
        double[] rootCentre = {root.cx(), -root.cy(), 0};
        for (SvgPage.R f : faces) {
            int[] r = read.get(f);
            Side s = Side.of(r[0]);
            double[][] tf = T.get(f);
            double[] n = mul(R0, mul3(tf, new double[] {0, 0, 1}));
            double[] ax = mul(R0, mul3(tf, new double[] {r[1], -r[2], 0}));
            assertVec(n, s.normal, "normal of side " + s.number);
            assertVec(ax, s.markerAxis, "marker axis of side " + s.number);
            // The face centre lies on the box: box centre = root centre − h/2 · z.
            double[] c3 = sub(apply(tf, new double[] {f.cx(), -f.cy(), 0}), apply(T.get(root), rootCentre));
            double[] cb = mul(R0, c3);
            cb[2] += h / 2;
            double half = s.verticalExtent(box) * 1000 / 2;
            assertVec(new double[] {cb[0] / half, cb[1] / half, cb[2] / half}, s.normal, "centre of side " + s.number);
            // Face size: along its marker axis, the box's extent on that axis.
            double along = Math.abs(r[1]) == 1 ? f.w() : f.h();
            int axis = s.markerAxis.x() != 0 ? 0 : 1;
            assertThat(along).isCloseTo(axis == 0 ? l : w, within(1e-6));
        }
    }

    static boolean onBoundary(SvgPage.R r, SvgPage.L l) {
        double eps = 1e-6;
        boolean horiz = Math.abs(l.y1() - l.y2()) < eps;
        if (horiz) return (Math.abs(l.y1() - r.y()) < eps || Math.abs(l.y1() - r.y() - r.h()) < eps)
                && Math.min(l.x1(), l.x2()) >= r.x() - eps && Math.max(l.x1(), l.x2()) <= r.x() + r.w() + eps;
        return (Math.abs(l.x1() - r.x()) < eps || Math.abs(l.x1() - r.x() - r.w()) < eps)
                && Math.min(l.y1(), l.y2()) >= r.y() - eps && Math.max(l.y1(), l.y2()) <= r.y() + r.h() + eps;
    }

    static void assertVec(double[] a, Vec3 b, String what) {
        assertThat(a[0]).as(what + " x").isCloseTo(b.x(), within(1e-6));
        assertThat(a[1]).as(what + " y").isCloseTo(b.y(), within(1e-6));
        assertThat(a[2]).as(what + " z").isCloseTo(b.z(), within(1e-6));
    }

    static double[][] axisAngle(double[] e, double t) {
        double c = Math.cos(t), s = Math.sin(t), v = 1 - c, x = e[0], y = e[1], z = e[2];
        return new double[][] {{c + x * x * v, x * y * v - z * s, x * z * v + y * s}, {y * x * v + z * s, c + y * y * v, y * z * v - x * s},
                {z * x * v - y * s, z * y * v + x * s, c + z * z * v}};
    }

    static double[] mul(double[][] m, double[] p) {
        return new double[] {m[0][0] * p[0] + m[0][1] * p[1] + m[0][2] * p[2], m[1][0] * p[0] + m[1][1] * p[1] + m[1][2] * p[2],
                m[2][0] * p[0] + m[2][1] * p[1] + m[2][2] * p[2]};
    }

    static double[] mul3(double[][] t, double[] p) { return mul(new double[][] {t[0], t[1], t[2]}, p); }
    static double[] apply(double[][] t, double[] p) { return add(mul3(t, p), t[3]); }
    static double[] add(double[] a, double[] b) { return new double[] {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
    static double[] sub(double[] a, double[] b) { return new double[] {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
    static double[] norm(double[] a) { double n = Math.sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); return new double[] {a[0] / n, a[1] / n, a[2] / n}; }

    static double[][] matmul(double[][] a, double[][] b) {
        double[][] c = new double[3][3];
        for (int i = 0; i < 3; i++) for (int j = 0; j < 3; j++) for (int k = 0; k < 3; k++) c[i][j] += a[i][k] * b[k][j];
        return c;
    }

    /** Filled rectangles of a PDF page (points, PDF's bottom-left origin) and their DeviceGray fill. */
    static final class RectGrabber extends PDFGraphicsStreamEngine {
        final List<double[]> filled = new ArrayList<>(); // x0, y0, x1, y1, grey
        private final List<Point2D> pending = new ArrayList<>();

        RectGrabber(PDPage page) { super(page); }

        @Override public void appendRectangle(Point2D p0, Point2D p1, Point2D p2, Point2D p3) { pending.addAll(List.of(p0, p1, p2, p3)); }
        @Override public void fillPath(int windingRule) throws java.io.IOException {
            float[] c = getGraphicsState().getNonStrokingColor().getComponents();
            for (int i = 0; i + 3 < pending.size(); i += 4) {
                double x0 = Double.MAX_VALUE, y0 = Double.MAX_VALUE, x1 = -Double.MAX_VALUE, y1 = -Double.MAX_VALUE;
                for (int k = 0; k < 4; k++) { Point2D p = pending.get(i + k); x0 = Math.min(x0, p.getX()); y0 = Math.min(y0, p.getY()); x1 = Math.max(x1, p.getX()); y1 = Math.max(y1, p.getY()); }
                filled.add(new double[] {x0, y0, x1, y1, c[0]});
            }
            pending.clear();
        }
        @Override public void drawImage(PDImage pdImage) {}
        @Override public void clip(int windingRule) {}
        @Override public void moveTo(float x, float y) {}
        @Override public void lineTo(float x, float y) {}
        @Override public void curveTo(float x1, float y1, float x2, float y2, float x3, float y3) {}
        @Override public Point2D getCurrentPoint() { return new Point2D.Float(); }
        @Override public void closePath() {}
        @Override public void endPath() { pending.clear(); }
        @Override public void strokePath() { pending.clear(); }
        @Override public void fillAndStrokePath(int windingRule) throws java.io.IOException { fillPath(windingRule); }
        @Override public void shadingFill(COSName shadingName) {}
    }

    @Test
    void pdfHasThePaperSizeAndEveryRectangleAtItsMillimetres() throws Exception {
        Drawing d = BoxNet.draw(PAPER_BOX, PageSize.LETTER, true);
        Path pdf = dir.resolve("box.pdf");
        PdfSheet.write(d, pdf);
        try (PDDocument doc = Loader.loadPDF(pdf.toFile())) {
            PDPage page = doc.getPage(0);
            double mmPerPt = 25.4 / 72;
            assertThat(page.getMediaBox().getWidth() * mmPerPt).isCloseTo(215.9, within(0.01));
            assertThat(page.getMediaBox().getHeight() * mmPerPt).isCloseTo(279.4, within(0.01));
            RectGrabber g = new RectGrabber(page);
            g.processPage(page);
            assertThat(g.filled).hasSize(d.rects().size());
            for (int i = 0; i < d.rects().size(); i++) {
                Drawing.Rect r = d.rects().get(i);
                double[] q = g.filled.get(i);
                // PDF y grows upward from the page's bottom edge.
                assertThat(q[0] * mmPerPt).isCloseTo(r.x(), within(0.01));
                assertThat(q[2] * mmPerPt).isCloseTo(r.x() + r.w(), within(0.01));
                assertThat(279.4 - q[3] * mmPerPt).isCloseTo(r.y(), within(0.01));
                assertThat(279.4 - q[1] * mmPerPt).isCloseTo(r.y() + r.h(), within(0.01));
                assertThat((double) q[4]).isCloseTo(r.grey(), within(1e-6));
            }
            // The six marker outer rectangles: 7u × 3u in millimetres, read from the PDF itself.
            double u = PAPER_BOX.module() * 1000;
            long markers = g.filled.stream().filter(q -> {
                double a = (q[2] - q[0]) * mmPerPt, b = (q[3] - q[1]) * mmPerPt;
                return q[4] == 1 && Math.abs(Math.max(a, b) - 7 * u) < 0.01 && Math.abs(Math.min(a, b) - 3 * u) < 0.01;
            }).count();
            assertThat(markers).isEqualTo(6);
        }
    }

    @Test
    void renderedPdfIsReadByTheDetectorAtTheModuleTheScaleImplies() throws Exception {
        Path pdf = dir.resolve("box.pdf");
        PdfSheet.write(BoxNet.draw(PAPER_BOX, PageSize.LETTER, true), pdf);
        float dpi = 60;
        BufferedImage img = PdfSheet.render(pdf, dpi);
        assertThat(img.getWidth()).isCloseTo((int) Math.round(215.9 / 25.4 * dpi), within(1));
        DetectionResult r = new MarkerDetector().detect(AwtImages.toRgb(img));
        List<MarkerObservation> ms = r.markers();
        assertThat(ms.stream().map(MarkerObservation::side).sorted().toList()).containsExactly(1, 2, 3, 4, 5, 6);
        double expectPx = PAPER_BOX.module() * 1000 / 25.4 * dpi;
        for (MarkerObservation m : ms) assertThat(m.modulePx()).as("side %d", m.side()).isCloseTo(expectPx, within(0.01 * expectPx));
        // Reading directions as laid out: sides 1-4 left to right (0°), 5 and 6 bottom to top (90°).
        for (MarkerObservation m : ms) {
            double expect = m.side() >= 5 ? 90 : 0;
            double err = Math.abs(((m.angleImgDeg() - expect) % 360 + 540) % 360 - 180);
            assertThat(err).as("side %d angle %.2f", m.side(), m.angleImgDeg()).isLessThan(0.5);
        }
    }

    @Test
    void singleMarkerIsItsModuleTimesSevenByThree() throws Exception {
        SvgPage svg = new SvgPage(SvgSheet.toSvg(BoxNet.single(3, 10.0, PageSize.A4, true)));
        SvgPage.R m = svg.role("marker").get(0), f = svg.role("face").get(0);
        assertThat(m.w()).isCloseTo(70, within(1e-6));
        assertThat(m.h()).isCloseTo(30, within(1e-6));
        assertThat(f.w()).isCloseTo(90, within(1e-6));
        assertThat(f.h()).isCloseTo(50, within(1e-6));
        assertThat(svg.read(m)).containsExactly(3, 1, 0);
        assertThat(svg.lines.stream().filter(x -> x.kind().equals("cut")).count()).isEqualTo(4);
    }

    @Test
    void refusesANetThatDoesNotFitThePage() {
        assertThatThrownBy(() -> BoxNet.draw(BoxDimensions.of(0.30, 0.20, 0.10), PageSize.LETTER, true))
                .isInstanceOf(IllegalArgumentException.class)
                .hasMessageContaining("500.0 × 600.0 mm").hasMessageContaining("letter").hasMessageContaining("print the sides one by one")
                .satisfies(e -> assertThat(((PrintRefusal) e).reason()).isEqualTo(PrintRefusal.Reason.NET_TOO_LARGE_FOR_PAGE));
        // The paper's box fits both papers (A4 only just: its net is 200 mm wide, A4 has 200 mm inside the margins).
        BoxNet.draw(PAPER_BOX, PageSize.A4, true);
        assertThatThrownBy(() -> BoxNet.draw(new BoxDimensions(0.10, 0.05, 0.06, 0.005), PageSize.A4, true)).hasMessageContaining("a4");
    }

    @Test
    void refusesAStatedModuleTooLargeForAFace() {
        assertThatThrownBy(() -> BoxNet.draw(new BoxDimensions(0.04, 0.04, 0.08, 0.0045), PageSize.LETTER, true))
                .hasMessageContaining("4.500 mm").hasMessageContaining("quiet zone").hasMessageContaining("at most 4.444 mm");
        // A stated 5.556 mm on 0.08 × 0.04 × 0.05 m (what the old face-edge rule gave): side 5.s marker runs along the
        // 40 mm Width and needs 9u = 50 mm. Refused, naming the module that fits (40 / 9 = 4.444 mm), which marker.md.s
        // rule u = min(L/9, W/9, H/5) now gives by default.
        assertThatThrownBy(() -> BoxNet.draw(new BoxDimensions(0.08, 0.04, 0.05, 0.05 / 9), PageSize.LETTER, true))
                .hasMessageContaining("side 5").hasMessageContaining("at most 4.444 mm");
        assertThat(BoxDimensions.of(0.08, 0.04, 0.05).module()).isCloseTo(0.04 / 9, within(1e-12));
        BoxNet.draw(BoxDimensions.of(0.08, 0.04, 0.05), PageSize.LETTER, true);
        BoxNet.draw(new BoxDimensions(0.08, 0.04, 0.05, 0.0044), PageSize.LETTER, true);
    }

    /** The printed calibration sheet, rendered from its PDF, is detected and identified marker by marker where the layout says. */
    @Test
    void renderedCalibrationPdfIsIdentifiedByTheCalibrator() throws Exception {
        for (PageSize p : PageSize.values()) {
            CalibrationSheet sheet = CalibrationSheet.of(p);
            Path pdf = dir.resolve("cal-" + p.label() + ".pdf");
            PdfSheet.write(sheet.draw(false), pdf);
            float dpi = 60;
            BufferedImage img = PdfSheet.render(pdf, dpi);
            List<MarkerObservation> seen = new MarkerDetector().detect(AwtImages.toRgb(img)).markers();
            List<org.autoid.pose.core.calib.SheetMatcher.Match> ms = org.autoid.pose.core.calib.SheetMatcher.match(sheet, seen);
            assertThat(ms).hasSize(sheet.markers().size());
            double pxPerMm = dpi / 25.4;
            double gy = PageSize.MARGIN_MM + CalibrationSheet.gridSize()[1] * 1000 / 2; // grid centre, mm from the top
            for (var m : ms) {
                double u = (p.widthMm / 2 + m.marker().x() * 1000) * pxPerMm, v = (gy - m.marker().y() * 1000) * pxPerMm;
                // PDFBox's rasterizer puts these edges on whole pixels: up to half a pixel (0.21 mm at 60 dpi) off.
                assertThat(m.seen().u()).as("marker %d", m.marker().index()).isCloseTo(u, within(0.6));
                assertThat(m.seen().v()).as("marker %d", m.marker().index()).isCloseTo(v, within(0.6));
                assertThat(m.seen().modulePx()).isCloseTo(6 * pxPerMm, within(0.02 * 6 * pxPerMm));
            }
        }
    }

    @Test
    void calibrationSheetPrintsTheLayoutTheCalibratorAssumes() throws Exception {
        for (PageSize p : PageSize.values()) {
            CalibrationSheet sheet = CalibrationSheet.of(p);
            SvgPage svg = new SvgPage(SvgSheet.toSvg(sheet.draw(false)));
            List<SvgPage.R> ms = svg.role("marker");
            assertThat(ms).hasSize(sheet.markers().size());
            // Grid centre on the page: the mean of the marker centres (the layout is symmetric).
            double gx = ms.stream().mapToDouble(SvgPage.R::cx).average().orElseThrow(), gy = ms.stream().mapToDouble(SvgPage.R::cy).average().orElseThrow();
            assertThat(gx).isCloseTo(p.widthMm / 2, within(1e-6));
            int[] perCode = new int[7];
            for (CalibrationSheet.Placed pl : sheet.markers()) {
                double px = gx + pl.x() * 1000, py = gy - pl.y() * 1000; // sheet Y is toward the page's top
                SvgPage.R m = ms.stream().filter(r -> Math.abs(r.cx() - px) < 1e-6 && Math.abs(r.cy() - py) < 1e-6).findFirst().orElseThrow();
                assertThat(m.w()).isCloseTo(42, within(1e-6));
                assertThat(m.h()).isCloseTo(18, within(1e-6));
                assertThat(svg.read(m)).containsExactly(pl.side(), 1, 0); // reads left to right: sheet +X
                perCode[pl.side()]++;
            }
            for (int s = 1; s <= 6; s++) assertThat(perCode[s]).isGreaterThanOrEqualTo(5);
            for (SvgPage.R r : svg.rects) {
                assertThat(r.x()).isGreaterThanOrEqualTo(PageSize.MARGIN_MM - 1e-9);
                assertThat(r.x() + r.w()).isLessThanOrEqualTo(p.widthMm - PageSize.MARGIN_MM + 1e-9);
                assertThat(r.y() + r.h()).isLessThanOrEqualTo(p.heightMm - PageSize.MARGIN_MM + 1e-9);
            }
        }
    }
}

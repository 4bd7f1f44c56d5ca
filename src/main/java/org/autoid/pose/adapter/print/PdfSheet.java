package org.autoid.pose.adapter.print;

import org.apache.pdfbox.pdmodel.PDDocument;
import org.apache.pdfbox.pdmodel.PDDocumentInformation;
import org.apache.pdfbox.pdmodel.PDPage;
import org.apache.pdfbox.pdmodel.PDPageContentStream;
import org.apache.pdfbox.pdmodel.common.PDRectangle;
import org.apache.pdfbox.pdmodel.font.PDType1Font;
import org.apache.pdfbox.pdmodel.font.Standard14Fonts;
import org.apache.pdfbox.rendering.ImageType;
import org.apache.pdfbox.rendering.PDFRenderer;
import org.autoid.pose.adapter.files.AtomicFiles;
import org.autoid.pose.core.print.Drawing;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Path;

/**
 * A {@link Drawing} as a one-page PDF through Apache PDFBox: the page is the paper size exactly
 * (mm × 72 / 25.4 points), filled rectangles in DeviceGray, y flipped from the drawing's
 * top-left origin to PDF's bottom-left. Printed "actual size" (no fit-to-page), the page is true scale.
 */
public final class PdfSheet {
    private PdfSheet() {}

    public static final double PT_PER_MM = 72 / 25.4;

    public static PDDocument toPdf(Drawing d) throws IOException {
        PDDocument doc = new PDDocument();
        float pw = (float) (d.page().widthMm * PT_PER_MM), ph = (float) (d.page().heightMm * PT_PER_MM);
        PDPage page = new PDPage(new PDRectangle(pw, ph));
        doc.addPage(page);
        PDDocumentInformation info = new PDDocumentInformation();
        info.setTitle(d.title());
        info.setCreator("pose markers");
        doc.setDocumentInformation(info);
        PDType1Font font = new PDType1Font(Standard14Fonts.FontName.HELVETICA);
        try (PDPageContentStream cs = new PDPageContentStream(doc, page)) {
            for (Drawing.Rect r : d.rects()) {
                cs.setNonStrokingColor((float) r.grey());
                cs.addRect(x(r.x()), y(d, r.y() + r.h()), (float) (r.w() * PT_PER_MM), (float) (r.h() * PT_PER_MM));
                cs.fill();
            }
            cs.setStrokingColor(0.5f);
            cs.setLineWidth((float) (0.25 * PT_PER_MM));
            for (Drawing.Line l : d.lines()) {
                if (l.kind() == Drawing.LineKind.FOLD) cs.setLineDashPattern(new float[] {(float) (2 * PT_PER_MM), (float) (1.5 * PT_PER_MM)}, 0);
                else cs.setLineDashPattern(new float[0], 0);
                cs.moveTo(x(l.x1()), y(d, l.y1()));
                cs.lineTo(x(l.x2()), y(d, l.y2()));
                cs.stroke();
            }
            for (Drawing.Text t : d.texts()) {
                cs.beginText();
                cs.setNonStrokingColor((float) t.grey());
                cs.setFont(font, (float) (t.sizeMm() * PT_PER_MM));
                cs.newLineAtOffset(x(t.x()), y(d, t.y()));
                cs.showText(t.text());
                cs.endText();
            }
        }
        return doc;
    }

    private static float x(double mm) { return (float) (mm * PT_PER_MM); }
    private static float y(Drawing d, double mm) { return (float) ((d.page().heightMm - mm) * PT_PER_MM); }

    public static void write(Drawing d, Path file) throws IOException {
        Path tmp = AtomicFiles.temporaryFor(file);
        try (PDDocument doc = toPdf(d)) {
            doc.save(tmp.toFile());
        }
        AtomicFiles.commit(tmp, file);
    }

    /** Renders page 1 of a PDF at {@code dpi} (for previews and the scale tests). */
    public static BufferedImage render(Path pdf, float dpi) throws IOException {
        try (PDDocument doc = org.apache.pdfbox.Loader.loadPDF(pdf.toFile())) {
            PDFRenderer r = new PDFRenderer(doc);
            // Antialiased, unsnapped geometry: edges land where the page puts them, to a fraction of a pixel.
            java.awt.RenderingHints hints = new java.awt.RenderingHints(java.awt.RenderingHints.KEY_ANTIALIASING, java.awt.RenderingHints.VALUE_ANTIALIAS_ON);
            hints.put(java.awt.RenderingHints.KEY_STROKE_CONTROL, java.awt.RenderingHints.VALUE_STROKE_PURE);
            hints.put(java.awt.RenderingHints.KEY_RENDERING, java.awt.RenderingHints.VALUE_RENDER_QUALITY);
            hints.put(java.awt.RenderingHints.KEY_TEXT_ANTIALIASING, java.awt.RenderingHints.VALUE_TEXT_ANTIALIAS_ON);
            r.setRenderingHints(hints);
            return r.renderImageWithDPI(0, dpi, ImageType.RGB);
        }
    }
}

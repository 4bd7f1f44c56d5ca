package org.autoid.pose.adapter.print;

import org.autoid.pose.adapter.image.AwtImages;
import org.autoid.pose.core.calib.CalibrationSheet;
import org.autoid.pose.core.calib.CalibrationViews;
import org.autoid.pose.core.calib.SheetMatcher;
import org.autoid.pose.core.geometry.CameraParams;
import org.autoid.pose.core.geometry.BoxDimensions;
import org.autoid.pose.core.print.BoxNet;
import org.autoid.pose.core.print.PageSize;
import org.autoid.pose.core.sim.SheetRenderer;
import org.autoid.pose.core.vision.MarkerDetector;

import javax.imageio.ImageIO;
import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.geom.Path2D;
import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;

/**
 * Writes the pictures of docs/calibration.md: {@code java -cp ... DocImages docs/img}. A rendered
 * calibration view (VGA, 10° tilt) with the identified markers outlined and numbered, and the
 * paper box's net and the calibration sheet rendered from their PDFs through PDFBox.
 */
public final class DocImages {
    public static void main(String[] args) throws Exception {
        Path dir = Path.of(args.length > 0 ? args[0] : "docs/img");
        Files.createDirectories(dir);
        CameraParams cam = CameraParams.of(640, 480, 0.60, 50, CameraParams.squarePixelFovY(50, 640, 480), 10, -6, -0.08);
        double[] fp = CalibrationViews.footprint(cam);
        SheetRenderer.Spec s = CalibrationViews.spec(cam, fp[0] - 0.03, fp[1] + 0.01, 75, 0, 3);
        // Without sensor noise: the picture stays small as a PNG.
        s = new SheetRenderer.Spec(s.camera(), s.markers(), s.moduleM(), s.paperW(), s.paperH(), s.paperOffX(), s.paperOffY(), s.sheetX(), s.sheetY(),
                s.sheetYawDeg(), s.sheetZ(), s.lightPrint(), s.supersampling(), 0, s.blurSigma(), s.seed());
        SheetRenderer.Result r = SheetRenderer.render(s);
        var seen = new MarkerDetector().detect(r.image()).markers();
        var matches = SheetMatcher.match(CalibrationViews.SHEET, seen);
        BufferedImage img = AwtImages.toBufferedImage(r.image());
        Graphics2D g = img.createGraphics();
        g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
        g.setStroke(new BasicStroke(1.5f));
        for (SheetMatcher.Match m : matches) {
            double[] c = m.seen().corners();
            Path2D p = new Path2D.Double();
            p.moveTo(c[0], c[1]);
            for (int i = 1; i < 4; i++) p.lineTo(c[2 * i], c[2 * i + 1]);
            p.closePath();
            g.setColor(new Color(0, 170, 255));
            g.draw(p);
            g.setColor(new Color(255, 80, 0));
            g.fillOval((int) Math.round(c[0]) - 3, (int) Math.round(c[1]) - 3, 6, 6); // the marker's (-3.5, -1.5) corner
            g.drawString("#" + m.marker().index(), (float) m.seen().u() - 8, (float) m.seen().v() + 4);
        }
        g.dispose();
        ImageIO.write(img, "png", dir.resolve("calibration-view.png").toFile());
        System.out.println(matches.size() + " of " + seen.size() + " markers identified");
        Path tmp = Files.createTempFile("net", ".pdf");
        PdfSheet.write(BoxNet.draw(new BoxDimensions(0.10, 0.05, 0.05, 0.005), PageSize.LETTER, true), tmp);
        ImageIO.write(PdfSheet.render(tmp, 40), "png", dir.resolve("marker-net.png").toFile());
        PdfSheet.write(CalibrationSheet.of(PageSize.LETTER).draw(false), tmp);
        ImageIO.write(PdfSheet.render(tmp, 40), "png", dir.resolve("calibration-sheet.png").toFile());
        Files.delete(tmp);
    }
}

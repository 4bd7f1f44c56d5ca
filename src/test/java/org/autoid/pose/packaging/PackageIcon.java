package org.autoid.pose.packaging;

import org.autoid.pose.core.print.Drawing;
import org.autoid.pose.core.print.MarkerArt;
import org.autoid.pose.core.print.PageSize;

import javax.imageio.ImageIO;
import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.geom.Rectangle2D;
import java.awt.geom.RoundRectangle2D;
import java.awt.image.BufferedImage;
import java.nio.file.Path;

/**
 * The package's icon ({@code src/deb/resources/pose.png}, the desktop entry's): side 1's marker as
 * {@link MarkerArt} draws it for the printed nets, light on a dark box face, 128 × 128 px.
 * {@code java -cp target/classes:target/test-classes org.autoid.pose.packaging.PackageIcon src/deb/resources/pose.png};
 * {@code PackageIconTest} checks that the committed file is this drawing.
 */
public final class PackageIcon {
    static final int SIZE = 128;
    static final double MODULE_PX = 15;

    public static void main(String[] args) throws Exception {
        ImageIO.write(draw(), "png", Path.of(args.length > 0 ? args[0] : "src/deb/resources/pose.png").toFile());
    }

    static BufferedImage draw() {
        Drawing d = new Drawing(PageSize.LETTER); // units: pixels here instead of mm
        MarkerArt.draw(d, 1, SIZE / 2.0, SIZE / 2.0, MODULE_PX, MarkerArt.Dir.RIGHT, true);
        BufferedImage img = new BufferedImage(SIZE, SIZE, BufferedImage.TYPE_INT_ARGB);
        Graphics2D g = img.createGraphics();
        g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
        g.setColor(new Color(0x23, 0x2b, 0x38)); // the box face
        g.fill(new RoundRectangle2D.Double(4, 4, SIZE - 8, SIZE - 8, 24, 24));
        for (Drawing.Rect r : d.rects()) {
            int v = (int) Math.round(r.grey() * 255);
            g.setColor(r.grey() > 0.5 ? new Color(v, v, v) : new Color(0x23, 0x2b, 0x38));
            g.fill(new Rectangle2D.Double(r.x(), r.y(), r.w(), r.h()));
        }
        g.dispose();
        return img;
    }
}

package org.autoid.pose.app.gui;

import org.autoid.pose.core.vision.image.RgbU8;

import javax.imageio.ImageIO;
import java.awt.image.BufferedImage;
import java.awt.image.IndexColorModel;
import java.awt.image.WritableRaster;
import java.io.IOException;
import java.nio.file.Path;

/**
 * Writes a screenshot as an 8-bit palette PNG (a 6 × 6 × 6 colour cube and 40 greys, nearest
 * colour, no dithering) so the docs' window pictures stay small: the rendered camera image's pixel
 * noise is what makes a full-colour PNG of the window large.
 */
final class PalettePng {
    private static final int GREYS = 40;
    private static final IndexColorModel PALETTE;

    static {
        byte[] r = new byte[256], g = new byte[256], b = new byte[256];
        int n = 0;
        for (int i = 0; i < 6; i++) for (int j = 0; j < 6; j++) for (int k = 0; k < 6; k++, n++) { r[n] = (byte) (51 * i); g[n] = (byte) (51 * j); b[n] = (byte) (51 * k); }
        for (int i = 0; i < GREYS; i++, n++) r[n] = g[n] = b[n] = (byte) Math.round(i * 255.0 / (GREYS - 1));
        PALETTE = new IndexColorModel(8, 256, r, g, b);
    }

    private PalettePng() {}

    static void write(RgbU8 img, Path file) throws IOException {
        BufferedImage out = new BufferedImage(img.width, img.height, BufferedImage.TYPE_BYTE_INDEXED, PALETTE);
        WritableRaster ras = out.getRaster();
        for (int y = 0; y < img.height; y++)
            for (int x = 0; x < img.width; x++) {
                int o = img.index(x, y);
                int rr = img.data[o] & 255, gg = img.data[o + 1] & 255, bb = img.data[o + 2] & 255;
                ras.setSample(x, y, 0, nearest(rr, gg, bb));
            }
        if (!ImageIO.write(out, "png", file.toFile())) throw new IOException("no PNG writer");
    }

    /** The nearer of the cube's colour and the nearest grey. */
    private static int nearest(int r, int g, int b) {
        int i = (r + 25) / 51, j = (g + 25) / 51, k = (b + 25) / 51;
        int cube = 36 * i + 6 * j + k;
        long dc = sq(r - 51 * i) + sq(g - 51 * j) + sq(b - 51 * k);
        int grey = (int) Math.round((r + g + b) / 3.0 * (GREYS - 1) / 255.0);
        int gv = (int) Math.round(grey * 255.0 / (GREYS - 1));
        long dg = sq(r - gv) + sq(g - gv) + sq(b - gv);
        return dg < dc ? 216 + grey : cube;
    }

    private static long sq(long v) { return v * v; }
}

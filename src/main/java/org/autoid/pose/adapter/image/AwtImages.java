package org.autoid.pose.adapter.image;

import org.autoid.pose.core.vision.image.GrayU8;
import org.autoid.pose.core.vision.image.RgbU8;

import java.awt.image.BufferedImage;
import java.awt.image.DataBufferByte;
import java.awt.image.DataBufferInt;

/**
 * Converts between {@link BufferedImage} and the flat-array images, once per frame: the common
 * raster layouts are copied straight from their backing arrays; anything else is first drawn
 * once into a {@code TYPE_3BYTE_BGR} image. Never {@code getRGB} per pixel.
 */
public final class AwtImages {
    private AwtImages() {}

    public static RgbU8 toRgb(BufferedImage img) {
        int w = img.getWidth(), h = img.getHeight();
        RgbU8 out = new RgbU8(w, h);
        switch (img.getType()) {
            case BufferedImage.TYPE_3BYTE_BGR -> {
                byte[] src = ((DataBufferByte) img.getRaster().getDataBuffer()).getData();
                byte[] dst = out.data;
                int n = w * h * 3;
                for (int i = 0; i < n; i += 3) { dst[i] = src[i + 2]; dst[i + 1] = src[i + 1]; dst[i + 2] = src[i]; }
            }
            case BufferedImage.TYPE_INT_RGB, BufferedImage.TYPE_INT_ARGB -> {
                int[] src = ((DataBufferInt) img.getRaster().getDataBuffer()).getData();
                byte[] dst = out.data;
                for (int i = 0, j = 0; i < w * h; i++, j += 3) {
                    int p = src[i];
                    dst[j] = (byte) (p >> 16); dst[j + 1] = (byte) (p >> 8); dst[j + 2] = (byte) p;
                }
            }
            case BufferedImage.TYPE_BYTE_GRAY -> {
                byte[] src = ((DataBufferByte) img.getRaster().getDataBuffer()).getData();
                byte[] dst = out.data;
                for (int i = 0, j = 0; i < w * h; i++, j += 3) { byte g = src[i]; dst[j] = g; dst[j + 1] = g; dst[j + 2] = g; }
            }
            default -> {
                BufferedImage bgr = new BufferedImage(w, h, BufferedImage.TYPE_3BYTE_BGR);
                var g = bgr.createGraphics();
                g.drawImage(img, 0, 0, null);
                g.dispose();
                return toRgb(bgr);
            }
        }
        return out;
    }

    public static BufferedImage toBufferedImage(RgbU8 img) {
        BufferedImage out = new BufferedImage(img.width, img.height, BufferedImage.TYPE_3BYTE_BGR);
        byte[] dst = ((DataBufferByte) out.getRaster().getDataBuffer()).getData();
        for (int y = 0; y < img.height; y++) {
            int s = img.offset + y * img.stride, d = y * img.width * 3;
            for (int x = 0; x < img.width; x++, s += 3, d += 3) { dst[d] = img.data[s + 2]; dst[d + 1] = img.data[s + 1]; dst[d + 2] = img.data[s]; }
        }
        return out;
    }

    public static BufferedImage toBufferedImage(GrayU8 img) {
        BufferedImage out = new BufferedImage(img.width, img.height, BufferedImage.TYPE_BYTE_GRAY);
        byte[] dst = ((DataBufferByte) out.getRaster().getDataBuffer()).getData();
        for (int y = 0; y < img.height; y++) System.arraycopy(img.data, img.offset + y * img.stride, dst, y * img.width, img.width);
        return out;
    }
}

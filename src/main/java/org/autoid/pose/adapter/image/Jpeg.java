package org.autoid.pose.adapter.image;

import org.autoid.pose.core.vision.image.RgbU8;

import javax.imageio.ImageIO;
import javax.imageio.ImageReader;
import javax.imageio.ImageWriteParam;
import javax.imageio.ImageWriter;
import javax.imageio.stream.ImageInputStream;
import javax.imageio.stream.ImageOutputStream;
import java.awt.image.BufferedImage;
import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.util.Iterator;

/** JPEG encoding at a given quality, and an in-memory round trip (the noisy-jpeg suite's compression). */
public final class Jpeg {
    private Jpeg() {}

    /** Encodes and decodes {@code img} in memory at {@code quality} 1..100; deterministic for the same input. */
    public static RgbU8 roundTrip(RgbU8 img, int quality) {
        try {
            return decode(encode(img, quality));
        } catch (IOException e) {
            throw new UncheckedIOException("in-memory JPEG round trip failed", e);
        }
    }

    public static byte[] encode(RgbU8 img, int quality) throws IOException {
        ByteArrayOutputStream bytes = new ByteArrayOutputStream(Math.max(1024, img.width * img.height / 4));
        try (ImageOutputStream out = ImageIO.createImageOutputStream(bytes)) {
            write(AwtImages.toBufferedImage(img), out, quality);
        }
        return bytes.toByteArray();
    }

    public static RgbU8 decode(byte[] jpeg) throws IOException {
        try (ImageInputStream in = ImageIO.createImageInputStream(new ByteArrayInputStream(jpeg))) {
            Iterator<ImageReader> it = ImageIO.getImageReaders(in);
            if (!it.hasNext()) throw new IOException("not a JPEG stream");
            ImageReader r = it.next();
            try {
                r.setInput(in, true, true);
                BufferedImage bi = r.read(0);
                return ImageFiles.toRgb(bi);
            } finally {
                r.dispose();
            }
        }
    }

    static void write(BufferedImage bi, ImageOutputStream out, int quality) throws IOException {
        if (quality < 1 || quality > 100) throw new IllegalArgumentException("JPEG quality must be 1..100, was " + quality);
        Iterator<ImageWriter> it = ImageIO.getImageWritersByFormatName("jpeg");
        if (!it.hasNext()) throw new IOException("no JPEG writer available");
        ImageWriter w = it.next();
        ImageWriteParam p = w.getDefaultWriteParam();
        p.setCompressionMode(ImageWriteParam.MODE_EXPLICIT);
        p.setCompressionQuality(quality / 100f);
        ImageFiles.writeWith(w, bi, out, p);
    }
}

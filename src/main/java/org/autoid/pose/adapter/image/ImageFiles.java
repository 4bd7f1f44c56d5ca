package org.autoid.pose.adapter.image;

import org.autoid.pose.core.vision.image.RgbU8;

import javax.imageio.IIOImage;
import javax.imageio.ImageIO;
import javax.imageio.ImageReader;
import javax.imageio.ImageWriteParam;
import javax.imageio.ImageWriter;
import javax.imageio.stream.ImageInputStream;
import javax.imageio.stream.ImageOutputStream;
import java.awt.color.ColorSpace;
import java.awt.image.BufferedImage;
import java.awt.image.Raster;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Iterator;
import java.util.List;
import java.util.Locale;

/**
 * Reads and writes image files (PNG, JPEG, BMP) via ImageIO. Reading checks the header's size
 * against a pixel cap before any pixel is decoded, so a small file claiming a huge image cannot
 * exhaust the heap; every failure is an {@link ImageReadException} naming the file and the problem.
 */
public final class ImageFiles {
    private ImageFiles() {}

    /** Default cap: 40 megapixels (an RGB copy is 120 MB). */
    public static final long DEFAULT_MAX_PIXELS = 40_000_000L;

    public static RgbU8 read(Path file) throws ImageReadException { return read(file, DEFAULT_MAX_PIXELS); }

    public static RgbU8 read(Path file, long maxPixels) throws ImageReadException {
        long size;
        try {
            if (!Files.isRegularFile(file)) throw new ImageReadException(file, Files.exists(file) ? "not a regular file" : "no such file");
            size = Files.size(file);
        } catch (IOException e) {
            if (e instanceof ImageReadException ire) throw ire;
            throw new ImageReadException(file, "cannot access the file (" + e.getMessage() + ")", e);
        }
        if (size == 0) throw new ImageReadException(file, "the file is empty");
        try (ImageInputStream in = ImageIO.createImageInputStream(file.toFile())) {
            if (in == null) throw new ImageReadException(file, "cannot open the file");
            Iterator<ImageReader> readers = ImageIO.getImageReaders(in);
            if (!readers.hasNext()) throw new ImageReadException(file, "unknown or unsupported image format (PNG, JPEG and BMP are supported)");
            ImageReader reader = readers.next();
            String format = reader.getFormatName().toUpperCase(Locale.ROOT);
            try {
                reader.setInput(in, true, true);
                int w, h;
                try {
                    w = reader.getWidth(0);
                    h = reader.getHeight(0);
                } catch (IOException | RuntimeException e) {
                    throw new ImageReadException(file, "corrupt " + format + " header (" + describe(e) + ")", e);
                }
                if (w <= 0 || h <= 0) throw new ImageReadException(file, format + " header gives an empty image " + w + "x" + h);
                if ((long) w * h > maxPixels)
                    throw new ImageReadException(file, format + " image is " + w + "x" + h + " = " + ((long) w * h)
                            + " pixels, over the limit of " + maxPixels + " pixels; refused before decoding");
                // Truncated or damaged data is often only a warning to ImageIO (a JPEG is then padded
                // with grey); a pose measured on invented pixels is worse than none, so warnings fail.
                List<String> warnings = new ArrayList<>();
                reader.addIIOReadWarningListener((src, msg) -> warnings.add(msg));
                BufferedImage img;
                try {
                    img = reader.read(0);
                } catch (IOException | RuntimeException e) {
                    throw new ImageReadException(file, "corrupt or truncated " + format + " data (" + describe(e) + ")", e);
                } catch (OutOfMemoryError e) {
                    throw new ImageReadException(file, "out of memory decoding a " + w + "x" + h + " " + format + " image", null);
                }
                if (!warnings.isEmpty()) throw new ImageReadException(file, "damaged " + format + " data: " + String.join("; ", warnings));
                if (img == null) throw new ImageReadException(file, "the decoder returned no image");
                return toRgb(img);
            } finally {
                reader.dispose();
            }
        } catch (ImageReadException e) {
            throw e;
        } catch (IOException | RuntimeException e) {
            throw new ImageReadException(file, describe(e), e);
        }
    }

    private static String describe(Throwable e) {
        StringBuilder sb = new StringBuilder(e.getClass().getSimpleName());
        if (e.getMessage() != null) sb.append(": ").append(e.getMessage());
        if (e.getCause() != null && e.getCause() != e) sb.append(", caused by ").append(describe(e.getCause()));
        return sb.toString();
    }

    /**
     * To RGB, once. Grey images (8- or 16-bit, with or without alpha) are copied from the raster's
     * first band: drawing them into an RGB image would pass them through Java2D's linear-grey
     * colour space and change their levels.
     */
    static RgbU8 toRgb(BufferedImage img) {
        int type = img.getType();
        if (type != BufferedImage.TYPE_BYTE_GRAY && img.getColorModel().getColorSpace().getType() == ColorSpace.TYPE_GRAY) {
            int w = img.getWidth(), h = img.getHeight();
            Raster r = img.getRaster();
            int bits = img.getColorModel().getComponentSize(0);
            int shift = Math.max(0, bits - 8);
            RgbU8 out = new RgbU8(w, h);
            int[] row = new int[w];
            for (int y = 0; y < h; y++) {
                r.getSamples(0, y, w, 1, 0, row);
                int o = out.index(0, y);
                for (int x = 0; x < w; x++, o += 3) {
                    int v = bits < 8 ? row[x] * 255 / ((1 << bits) - 1) : row[x] >> shift;
                    byte b = (byte) v;
                    out.data[o] = b; out.data[o + 1] = b; out.data[o + 2] = b;
                }
            }
            return out;
        }
        return AwtImages.toRgb(img);
    }

    /** Writes PNG (.png), BMP (.bmp) or JPEG (.jpg/.jpeg, quality 90) by the file's extension. */
    public static void write(RgbU8 img, Path file) throws IOException { write(img, file, 90); }

    /** As {@link #write(RgbU8, Path)}, with the JPEG quality 1..100 (ignored for PNG and BMP). */
    public static void write(RgbU8 img, Path file, int jpegQuality) throws IOException {
        String name = file.getFileName().toString().toLowerCase(Locale.ROOT);
        String format = name.endsWith(".png") ? "png" : name.endsWith(".bmp") ? "bmp"
                : name.endsWith(".jpg") || name.endsWith(".jpeg") ? "jpeg" : null;
        if (format == null) throw new IOException("cannot write " + file + ": unknown extension (use .png, .jpg, .jpeg or .bmp)");
        BufferedImage bi = AwtImages.toBufferedImage(img);
        Files.deleteIfExists(file);
        try (ImageOutputStream out = ImageIO.createImageOutputStream(file.toFile())) {
            if (out == null) throw new IOException("cannot open " + file + " for writing");
            if (format.equals("jpeg")) Jpeg.write(bi, out, jpegQuality);
            else if (!ImageIO.write(bi, format, out)) throw new IOException("no ImageIO writer for " + format);
        }
    }

    static void writeWith(ImageWriter writer, BufferedImage bi, ImageOutputStream out, ImageWriteParam param) throws IOException {
        try {
            writer.setOutput(out);
            writer.write(null, new IIOImage(bi, null, null), param);
        } finally {
            writer.dispose();
        }
    }
}

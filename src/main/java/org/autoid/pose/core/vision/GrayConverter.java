package org.autoid.pose.core.vision;

import org.autoid.pose.core.vision.image.GrayU8;
import org.autoid.pose.core.vision.image.RgbU8;

import java.util.Arrays;

/**
 * Colour to gray with the NTSC luma weights 0.299 R + 0.587 G + 0.114 B (paper §4.2), fused with
 * the 256-bin histogram the threshold needs, so the frame is read once.
 *
 * <p>Which histogram layout is fastest was measured, not assumed (docs/performance.md): the
 * full-resolution loop counts into one histogram; the decimated loop (the coarse image) into four
 * interleaved quarters of a caller-owned scratch array. Neither allocates. (One 32-bit load a
 * pixel instead of three byte loads was tried earlier and was no faster on this machine.)
 */
public final class GrayConverter {
    // 16-bit fixed point weights; they sum to 65536 so white stays 255.
    private static final int WR = 19595, WG = 38470, WB = 7471;
    /** Length of the scratch {@link #convertDecimated} counts into: four interleaved histograms. */
    public static final int SCRATCH = 1024;

    private GrayConverter() {}

    /**
     * Writes {@code dst} (same size as {@code src}) and fills {@code hist} (256 bins) if not null.
     * One plain loop, counting straight into {@code hist}: at full resolution that measured faster
     * here than two or four interleaved histograms (docs/performance.md), and allocates nothing.
     */
    public static void convert(RgbU8 src, GrayU8 dst, int[] hist) {
        checkSameSize(src, dst);
        byte[] s = src.data, d = dst.data;
        if (hist == null) {
            for (int y = 0; y < src.height; y++) {
                int si = src.offset + y * src.stride, di = dst.offset + y * dst.stride, end = di + src.width;
                for (; di < end; di++, si += 3) d[di] = (byte) gray(s, si);
            }
            return;
        }
        Arrays.fill(hist, 0, 256, 0);
        for (int y = 0; y < src.height; y++) {
            int si = src.offset + y * src.stride, di = dst.offset + y * dst.stride, end = di + src.width;
            for (; di < end; di++, si += 3) {
                int g = gray(s, si);
                d[di] = (byte) g;
                hist[g]++;
            }
        }
    }

    /**
     * Every {@code step}-th pixel of every {@code step}-th row, to gray, with the histogram of all of
     * them: the coarse image the detector searches first on large frames ({@code dst} is
     * {@code ⌊w/step⌋ × ⌊h/step⌋}; coarse pixel (i, j) is frame pixel (step·i, step·j)). Reads
     * 1/step of the frame's rows, so a fraction of its memory.
     */
    public static void convertDecimated(RgbU8 src, int step, GrayU8 dst, int[] hist, int[] scratch) {
        if (step < 1) throw new IllegalArgumentException("decimation step must be at least 1, not " + step);
        if (dst.width != src.width / step || dst.height != src.height / step)
            throw new IllegalArgumentException("coarse gray " + dst.width + "x" + dst.height + " is not 1/" + step + " of the colour size " + src.width + "x" + src.height);
        // Four pixels an iteration, each counted into its own quarter of the scratch: with strided
        // reads this measured faster than one histogram (the reverse of the full-resolution loop).
        int[] h = scratch;
        Arrays.fill(h, 0, SCRATCH, 0);
        byte[] s = src.data, d = dst.data;
        int p = 3 * step, rowStep = step * src.stride;
        int w = dst.width, w4 = w & ~3;
        for (int y = 0; y < dst.height; y++) {
            int row = src.offset + y * rowStep, drow = dst.offset + y * dst.stride;
            // One counter (x): the indices are linear in it, so the JIT can drop their bounds checks.
            for (int x = 0; x < w4; x += 4) {
                int si = row + x * p, di = drow + x;
                int g0 = gray(s, si), g1 = gray(s, si + p), g2 = gray(s, si + 2 * p), g3 = gray(s, si + 3 * p);
                d[di] = (byte) g0;
                d[di + 1] = (byte) g1;
                d[di + 2] = (byte) g2;
                d[di + 3] = (byte) g3;
                h[g0 & 255]++;
                h[256 + (g1 & 255)]++;
                h[512 + (g2 & 255)]++;
                h[768 + (g3 & 255)]++;
            }
            for (int x = w4; x < w; x++) {
                int g = gray(s, row + x * p);
                d[drow + x] = (byte) g;
                h[g & 255]++;
            }
        }
        for (int i = 0; i < 256; i++) hist[i] = h[i] + h[256 + i] + h[512 + i] + h[768 + i];
    }

    /**
     * Converts only the rectangle [x0, x1) × [y0, y1) of {@code src} into the same place of {@code dst};
     * returns the brightest gray value written (0 for an empty rectangle): whether light at clipping lies
     * there, which a coarse level's histogram can miss between its samples.
     */
    public static int convertRegion(RgbU8 src, GrayU8 dst, int x0, int y0, int x1, int y1) {
        byte[] s = src.data, d = dst.data;
        int max = 0;
        for (int y = y0; y < y1; y++) {
            int si = src.offset + y * src.stride + 3 * x0, di = dst.offset + y * dst.stride + x0, end = di + (x1 - x0);
            for (; di < end; di++, si += 3) {
                int g = gray(s, si);
                d[di] = (byte) g;
                max = Math.max(max, g);
            }
        }
        return max;
    }

    /** Histogram of a gray image (for frames that arrive gray). */
    public static void histogram(GrayU8 img, int[] hist) {
        Arrays.fill(hist, 0);
        for (int y = 0; y < img.height; y++) {
            int i = img.offset + y * img.stride, end = i + img.width;
            for (; i < end; i++) hist[img.data[i] & 0xFF]++;
        }
    }

    private static int gray(byte[] s, int i) {
        return (WR * (s[i] & 0xFF) + WG * (s[i + 1] & 0xFF) + WB * (s[i + 2] & 0xFF) + 32768) >>> 16;
    }

    private static void checkSameSize(RgbU8 src, GrayU8 dst) {
        if (dst.width != src.width || dst.height != src.height)
            throw new IllegalArgumentException("gray " + dst.width + "x" + dst.height + " differs from colour " + src.width + "x" + src.height);
    }
}

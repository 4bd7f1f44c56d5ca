package org.autoid.pose.core.vision;

import org.autoid.pose.core.vision.image.GrayU8;
import org.autoid.pose.core.vision.image.RgbU8;

import java.util.Arrays;

/**
 * Colour to gray with the NTSC luma weights 0.299 R + 0.587 G + 0.114 B (paper §4.2), fused with
 * the 256-bin histogram the threshold needs, so the frame is read once.
 *
 * <p>The histogram is counted into two interleaved halves of a caller-owned scratch array
 * (neighbouring pixels are usually the same gray, and one shared counter would make every
 * increment wait for the previous one); the detector passes its own, so a frame allocates nothing
 * here. (One 32-bit load a pixel instead of three byte loads was tried and was no faster on this
 * machine: docs/performance.md.)
 */
public final class GrayConverter {
    // 16-bit fixed point weights; they sum to 65536 so white stays 255.
    private static final int WR = 19595, WG = 38470, WB = 7471;
    /** Length of the scratch histogram the overloads with {@code scratch} need. */
    public static final int SCRATCH = 512;

    private GrayConverter() {}

    /** Writes {@code dst} (same size as {@code src}) and fills {@code hist} (256 bins) if not null. Allocates 2 KB; see the scratch overload. */
    public static void convert(RgbU8 src, GrayU8 dst, int[] hist) {
        convert(src, dst, hist, hist != null ? new int[SCRATCH] : null);
    }

    /** As {@link #convert(RgbU8, GrayU8, int[])}, counting into {@code scratch} ({@link #SCRATCH} ints, any content). */
    public static void convert(RgbU8 src, GrayU8 dst, int[] hist, int[] scratch) {
        if (dst.width != src.width || dst.height != src.height) throw new IllegalArgumentException("gray size differs from colour size");
        byte[] s = src.data, d = dst.data;
        int w = src.width;
        int[] h = scratch;
        if (hist != null) Arrays.fill(h, 0, SCRATCH, 0);
        for (int y = 0; y < src.height; y++) {
            int si = src.offset + y * src.stride, di = dst.offset + y * dst.stride, end = di + w;
            if (hist != null) {
                for (; di + 1 < end; di += 2, si += 6) {
                    int g0 = (WR * (s[si] & 0xFF) + WG * (s[si + 1] & 0xFF) + WB * (s[si + 2] & 0xFF) + 32768) >>> 16;
                    int g1 = (WR * (s[si + 3] & 0xFF) + WG * (s[si + 4] & 0xFF) + WB * (s[si + 5] & 0xFF) + 32768) >>> 16;
                    d[di] = (byte) g0;
                    d[di + 1] = (byte) g1;
                    h[g0]++;
                    h[256 + g1]++;
                }
                if (di < end) {
                    int g = (WR * (s[si] & 0xFF) + WG * (s[si + 1] & 0xFF) + WB * (s[si + 2] & 0xFF) + 32768) >>> 16;
                    d[di] = (byte) g;
                    h[g]++;
                }
            } else {
                for (; di < end; di++, si += 3)
                    d[di] = (byte) ((WR * (s[si] & 0xFF) + WG * (s[si + 1] & 0xFF) + WB * (s[si + 2] & 0xFF) + 32768) >>> 16);
            }
        }
        if (hist != null) for (int i = 0; i < 256; i++) hist[i] = h[i] + h[256 + i];
    }

    /**
     * Every second pixel of every second row, to gray, with the histogram: the coarse image the
     * detector searches first on large frames ({@code dst} is {@code ⌊w/2⌋ × ⌊h/2⌋}). Reads a
     * quarter of the frame. Allocates 2 KB; see the scratch overload.
     */
    public static void convertSubsampled(RgbU8 src, GrayU8 dst, int[] hist) {
        convertSubsampled(src, dst, hist, new int[SCRATCH]);
    }

    /** As {@link #convertSubsampled(RgbU8, GrayU8, int[])}, counting into {@code scratch} ({@link #SCRATCH} ints). */
    public static void convertSubsampled(RgbU8 src, GrayU8 dst, int[] hist, int[] scratch) {
        if (dst.width != src.width / 2 || dst.height != src.height / 2) throw new IllegalArgumentException("coarse gray must be half the colour size");
        int[] h = scratch;
        Arrays.fill(h, 0, SCRATCH, 0);
        byte[] s = src.data, d = dst.data;
        for (int y = 0; y < dst.height; y++) {
            int si = src.offset + 2 * y * src.stride, di = dst.offset + y * dst.stride, end = di + dst.width;
            for (; di + 1 < end; di += 2, si += 12) {
                int g0 = (WR * (s[si] & 0xFF) + WG * (s[si + 1] & 0xFF) + WB * (s[si + 2] & 0xFF) + 32768) >>> 16;
                int g1 = (WR * (s[si + 6] & 0xFF) + WG * (s[si + 7] & 0xFF) + WB * (s[si + 8] & 0xFF) + 32768) >>> 16;
                d[di] = (byte) g0;
                d[di + 1] = (byte) g1;
                h[g0]++;
                h[256 + g1]++;
            }
            if (di < end) {
                int g = (WR * (s[si] & 0xFF) + WG * (s[si + 1] & 0xFF) + WB * (s[si + 2] & 0xFF) + 32768) >>> 16;
                d[di] = (byte) g;
                h[g]++;
            }
        }
        for (int i = 0; i < 256; i++) hist[i] = h[i] + h[256 + i];
    }

    /** Converts only the rectangle [x0, x1) × [y0, y1) of {@code src} into the same place of {@code dst}. */
    public static void convertRegion(RgbU8 src, GrayU8 dst, int x0, int y0, int x1, int y1) {
        byte[] s = src.data, d = dst.data;
        for (int y = y0; y < y1; y++) {
            int si = src.offset + y * src.stride + 3 * x0, di = dst.offset + y * dst.stride + x0, end = di + (x1 - x0);
            for (; di < end; di++, si += 3)
                d[di] = (byte) ((WR * (s[si] & 0xFF) + WG * (s[si + 1] & 0xFF) + WB * (s[si + 2] & 0xFF) + 32768) >>> 16);
        }
    }

    /** Histogram of a gray image (for frames that arrive gray). */
    public static void histogram(GrayU8 img, int[] hist) {
        java.util.Arrays.fill(hist, 0);
        for (int y = 0; y < img.height; y++) {
            int i = img.offset + y * img.stride, end = i + img.width;
            for (; i < end; i++) hist[img.data[i] & 0xFF]++;
        }
    }
}

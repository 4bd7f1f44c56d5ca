package org.autoid.pose.core.vision;

import org.autoid.pose.core.vision.image.GrayU8;
import org.autoid.pose.core.vision.image.RgbU8;

/**
 * Colour to gray with the NTSC luma weights 0.299 R + 0.587 G + 0.114 B (paper §4.2), fused with
 * the 256-bin histogram the threshold needs, so the frame is read once.
 */
public final class GrayConverter {
    // 16-bit fixed point weights; they sum to 65536 so white stays 255.
    private static final int WR = 19595, WG = 38470, WB = 7471;

    private GrayConverter() {}

    /** Writes {@code dst} (same size as {@code src}) and adds every pixel to {@code hist} (256 bins, cleared first) if not null. */
    public static void convert(RgbU8 src, GrayU8 dst, int[] hist) {
        if (dst.width != src.width || dst.height != src.height) throw new IllegalArgumentException("gray size differs from colour size");
        if (hist != null) java.util.Arrays.fill(hist, 0);
        byte[] s = src.data, d = dst.data;
        int w = src.width;
        // Two interleaved histograms: neighbouring pixels are usually the same gray, and one shared
        // counter would make every increment wait for the previous one.
        int[] h0 = hist != null ? new int[256] : null, h1 = hist != null ? new int[256] : null;
        for (int y = 0; y < src.height; y++) {
            int si = src.offset + y * src.stride, di = dst.offset + y * dst.stride, end = di + w;
            if (hist != null) {
                for (; di + 1 < end; di += 2, si += 6) {
                    int g0 = (WR * (s[si] & 0xFF) + WG * (s[si + 1] & 0xFF) + WB * (s[si + 2] & 0xFF) + 32768) >>> 16;
                    int g1 = (WR * (s[si + 3] & 0xFF) + WG * (s[si + 4] & 0xFF) + WB * (s[si + 5] & 0xFF) + 32768) >>> 16;
                    d[di] = (byte) g0;
                    d[di + 1] = (byte) g1;
                    h0[g0]++;
                    h1[g1]++;
                }
                if (di < end) {
                    int g = (WR * (s[si] & 0xFF) + WG * (s[si + 1] & 0xFF) + WB * (s[si + 2] & 0xFF) + 32768) >>> 16;
                    d[di] = (byte) g;
                    h0[g]++;
                }
            } else {
                for (; di < end; di++, si += 3)
                    d[di] = (byte) ((WR * (s[si] & 0xFF) + WG * (s[si + 1] & 0xFF) + WB * (s[si + 2] & 0xFF) + 32768) >>> 16);
            }
        }
        if (hist != null) for (int i = 0; i < 256; i++) hist[i] = h0[i] + h1[i];
    }

    /**
     * Every second pixel of every second row, to gray, with the histogram: the coarse image the
     * detector searches first on large frames ({@code dst} is {@code ⌊w/2⌋ × ⌊h/2⌋}). Reads a
     * quarter of the frame.
     */
    public static void convertSubsampled(RgbU8 src, GrayU8 dst, int[] hist) {
        if (dst.width != src.width / 2 || dst.height != src.height / 2) throw new IllegalArgumentException("coarse gray must be half the colour size");
        int[] h = new int[512]; // two interleaved histograms, as in convert()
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

package org.autoid.pose.core.vision;

import org.autoid.pose.core.vision.image.GrayU8;
import org.autoid.pose.core.vision.image.RgbU8;

import java.lang.invoke.MethodHandles;
import java.lang.invoke.VarHandle;
import java.nio.ByteOrder;
import java.util.Arrays;

/**
 * Colour to gray with the NTSC luma weights 0.299 R + 0.587 G + 0.114 B (paper §4.2), fused with
 * the 256-bin histogram the threshold needs, so the frame is read once.
 *
 * <p>Why the loops look the way they do (docs/performance.md): one pixel is one unaligned 32-bit
 * load (R, G, B and the next byte) instead of three byte loads, each row is a loop over a single
 * counter so the JIT can hoist the bounds checks, and the histogram is counted into two
 * interleaved halves of a caller-owned scratch array (neighbouring pixels are usually the same
 * gray, and one shared counter would make every increment wait for the previous one).
 */
public final class GrayConverter {
    // 16-bit fixed point weights; they sum to 65536 so white stays 255.
    private static final int WR = 19595, WG = 38470, WB = 7471;
    /** Little-endian int view of a byte array: byte i is bits 0–7, i+1 bits 8–15, i+2 bits 16–23. */
    private static final VarHandle INT = MethodHandles.byteArrayViewVarHandle(int[].class, ByteOrder.LITTLE_ENDIAN);
    /** Length of the scratch histogram {@link #convert(RgbU8, GrayU8, int[], int[])} needs. */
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
        if (hist == null) {
            for (int y = 0; y < src.height; y++) grayRow(s, src.offset + y * src.stride, d, dst.offset + y * dst.stride, w, lastRowOfData(src, y));
            return;
        }
        int[] h = scratch;
        Arrays.fill(h, 0, SCRATCH, 0);
        for (int y = 0; y < src.height; y++) {
            int si = src.offset + y * src.stride, di = dst.offset + y * dst.stride;
            // The int load of pixel x reads one byte past it: the row's last pixel is read bytewise
            // when the data ends there.
            int n = lastRowOfData(src, y) ? w - 1 : w, pairs = n >> 1;
            for (int x = 0; x < pairs; x++) {
                int a = luma((int) INT.get(s, si + 6 * x)), b = luma((int) INT.get(s, si + 6 * x + 3));
                d[di + 2 * x] = (byte) a;
                d[di + 2 * x + 1] = (byte) b;
                h[a]++;
                h[256 + b]++;
            }
            for (int x = 2 * pairs; x < w; x++) {
                int g = lumaBytes(s, si + 3 * x);
                d[di + x] = (byte) g;
                h[g]++;
            }
        }
        for (int i = 0; i < 256; i++) hist[i] = h[i] + h[256 + i];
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
        int cw = dst.width;
        for (int y = 0; y < dst.height; y++) {
            // Coarse pixel x is full pixel 2x; its int load ends inside full pixel 2x + 1, always in the row.
            int si = src.offset + 2 * y * src.stride, di = dst.offset + y * dst.stride, pairs = cw >> 1;
            for (int x = 0; x < pairs; x++) {
                int a = luma((int) INT.get(s, si + 12 * x)), b = luma((int) INT.get(s, si + 12 * x + 6));
                d[di + 2 * x] = (byte) a;
                d[di + 2 * x + 1] = (byte) b;
                h[a]++;
                h[256 + b]++;
            }
            if ((cw & 1) != 0) {
                int g = lumaBytes(s, si + 6 * (cw - 1));
                d[di + cw - 1] = (byte) g;
                h[g]++;
            }
        }
        for (int i = 0; i < 256; i++) hist[i] = h[i] + h[256 + i];
    }

    /** Converts only the rectangle [x0, x1) × [y0, y1) of {@code src} into the same place of {@code dst}. */
    public static void convertRegion(RgbU8 src, GrayU8 dst, int x0, int y0, int x1, int y1) {
        if (x1 <= x0) return;
        byte[] s = src.data, d = dst.data;
        for (int y = y0; y < y1; y++)
            grayRow(s, src.offset + y * src.stride + 3 * x0, d, dst.offset + y * dst.stride + x0, x1 - x0,
                    x1 == src.width && lastRowOfData(src, y));
    }

    /** Histogram of a gray image (for frames that arrive gray). */
    public static void histogram(GrayU8 img, int[] hist) {
        Arrays.fill(hist, 0);
        for (int y = 0; y < img.height; y++) {
            int i = img.offset + y * img.stride, end = i + img.width;
            for (; i < end; i++) hist[img.data[i] & 0xFF]++;
        }
    }

    /** n pixels of one row; {@code bytewiseLast}: the data ends with this row's last pixel. */
    private static void grayRow(byte[] s, int si, byte[] d, int di, int n, boolean bytewiseLast) {
        int m = bytewiseLast ? n - 1 : n;
        for (int x = 0; x < m; x++) d[di + x] = (byte) luma((int) INT.get(s, si + 3 * x));
        if (bytewiseLast && n > 0) d[di + n - 1] = (byte) lumaBytes(s, si + 3 * (n - 1));
    }

    /** Whether the int load of row y's last pixel would read past the data. */
    private static boolean lastRowOfData(RgbU8 src, int y) {
        return src.offset + y * src.stride + 3 * src.width + 1 > src.data.length;
    }

    /** Luma of the R, G, B bytes in bits 0–23 of a little-endian int load. */
    private static int luma(int rgbx) {
        return (WR * (rgbx & 0xFF) + WG * ((rgbx >>> 8) & 0xFF) + WB * ((rgbx >>> 16) & 0xFF) + 32768) >>> 16;
    }

    private static int lumaBytes(byte[] s, int i) {
        return (WR * (s[i] & 0xFF) + WG * (s[i + 1] & 0xFF) + WB * (s[i + 2] & 0xFF) + 32768) >>> 16;
    }
}

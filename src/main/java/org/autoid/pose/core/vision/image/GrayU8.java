package org.autoid.pose.core.vision.image;

/**
 * An 8-bit gray image on a flat array (BoofCV's {@code GrayU8} layout): pixel (x, y) is
 * {@code data[offset + y * stride + x] & 0xFF}. Mutable on purpose: kernels write into
 * preallocated images so that a frame costs no allocation.
 */
public final class GrayU8 {
    public final byte[] data;
    public final int width, height, stride, offset;

    public GrayU8(int width, int height) {
        this(new byte[checkedSize(width, height, 1)], width, height, width, 0);
    }

    public GrayU8(byte[] data, int width, int height, int stride, int offset) {
        if (width < 0 || height < 0 || stride < width) throw new IllegalArgumentException("bad gray image shape " + width + "x" + height + " stride " + stride);
        if (height > 0 && (long) offset + (long) (height - 1) * stride + width > data.length) throw new IllegalArgumentException("gray data too short");
        this.data = data; this.width = width; this.height = height; this.stride = stride; this.offset = offset;
    }

    public int get(int x, int y) { return data[offset + y * stride + x] & 0xFF; }
    public void set(int x, int y, int v) { data[offset + y * stride + x] = (byte) v; }
    public int index(int x, int y) { return offset + y * stride + x; }

    static int checkedSize(int w, int h, int channels) {
        long n = (long) w * h * channels;
        if (w < 0 || h < 0 || n > Integer.MAX_VALUE - 16) throw new IllegalArgumentException("image too large: " + w + "x" + h);
        return (int) n;
    }
}

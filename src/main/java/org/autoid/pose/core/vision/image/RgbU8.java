package org.autoid.pose.core.vision.image;

/**
 * An interleaved 8-bit RGB image on a flat array: pixel (x, y) channel c is
 * {@code data[offset + y * stride + 3 * x + c]}, c = 0 red, 1 green, 2 blue.
 */
public final class RgbU8 {
    public final byte[] data;
    public final int width, height, stride, offset;

    public RgbU8(int width, int height) {
        this(new byte[GrayU8.checkedSize(width, height, 3)], width, height, width * 3, 0);
    }

    public RgbU8(byte[] data, int width, int height, int stride, int offset) {
        if (width < 0 || height < 0 || stride < 3 * width) throw new IllegalArgumentException("bad rgb image shape " + width + "x" + height + " stride " + stride);
        if (height > 0 && (long) offset + (long) (height - 1) * stride + 3L * width > data.length) throw new IllegalArgumentException("rgb data too short");
        this.data = data; this.width = width; this.height = height; this.stride = stride; this.offset = offset;
    }

    public int index(int x, int y) { return offset + y * stride + 3 * x; }

    public void set(int x, int y, int r, int g, int b) {
        int i = index(x, y);
        data[i] = (byte) r; data[i + 1] = (byte) g; data[i + 2] = (byte) b;
    }
}

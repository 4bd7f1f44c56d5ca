package org.autoid.pose.core.vision;

import org.autoid.pose.core.geometry.CameraParams;
import org.autoid.pose.core.vision.image.GrayU8;
import org.autoid.pose.core.vision.image.RgbU8;

/**
 * Lens correction (paper §4.1) with the paper's bilinear weighting of the four neighbours, for the
 * one-term radial model of geometry.md: each corrected pixel looks up where the lens put it,
 * {@code x_d = x (1 + k r²)}, and blends the four raw pixels around that point. The source
 * position and weights of every pixel are computed once per camera, so a frame costs one pass.
 * The corrected image keeps the camera's fx, fy, cx, cy with k = 0.
 */
public final class LensCorrection {
    private final int width, height;
    /** Raw index (y·width + x) of the top-left neighbour, or -1 when the source lies outside. */
    private final int[] src;
    /** Fractional position of the source in 1/256 px, packed as ax | ay << 16. */
    private final int[] frac;

    public LensCorrection(CameraParams cam) {
        width = cam.width(); height = cam.height();
        src = new int[width * height];
        frac = new int[width * height];
        double fx = cam.fx(), fy = cam.fy(), k = cam.lensK();
        for (int j = 0; j < height; j++)
            for (int i = 0; i < width; i++) {
                double x = (i + 0.5 - cam.cx()) / fx, y = (j + 0.5 - cam.cy()) / fy;
                double s = 1 + k * (x * x + y * y);
                // Continuous raw position, shifted so that integer values are pixel centres.
                double us = cam.cx() + fx * x * s - 0.5, vs = cam.cy() + fy * y * s - 0.5;
                int p = j * width + i;
                int x0 = (int) Math.floor(us), y0 = (int) Math.floor(vs);
                if (x0 < 0 || y0 < 0 || x0 + 1 >= width || y0 + 1 >= height) {
                    // Clamp at the border rather than leave a black rim where the lens pulled in.
                    if (us < -0.5 || vs < -0.5 || us > width - 0.5 || vs > height - 0.5) { src[p] = -1; continue; }
                    x0 = Math.max(0, Math.min(width - 2, x0)); y0 = Math.max(0, Math.min(height - 2, y0));
                }
                int ax = (int) Math.round(Math.max(0, Math.min(1, us - x0)) * 256);
                int ay = (int) Math.round(Math.max(0, Math.min(1, vs - y0)) * 256);
                src[p] = y0 * width + x0;
                frac[p] = ax | ay << 16;
            }
    }

    public GrayU8 apply(GrayU8 in, GrayU8 out) {
        check(in.width, in.height, out.width, out.height);
        byte[] d = in.data, o = out.data;
        for (int j = 0, p = 0; j < height; j++) {
            int orow = out.offset + j * out.stride;
            for (int i = 0; i < width; i++, p++) {
                int s = src[p];
                if (s < 0) { o[orow + i] = 0; continue; }
                int sy = s / width, sx = s - sy * width;
                int a = in.offset + sy * in.stride + sx, b = a + in.stride;
                int ax = frac[p] & 0xFFFF, ay = frac[p] >>> 16;
                int top = (d[a] & 0xFF) * (256 - ax) + (d[a + 1] & 0xFF) * ax;
                int bot = (d[b] & 0xFF) * (256 - ax) + (d[b + 1] & 0xFF) * ax;
                o[orow + i] = (byte) ((top * (256 - ay) + bot * ay + 32768) >>> 16);
            }
        }
        return out;
    }

    public RgbU8 apply(RgbU8 in, RgbU8 out) {
        check(in.width, in.height, out.width, out.height);
        byte[] d = in.data, o = out.data;
        for (int j = 0, p = 0; j < height; j++) {
            int orow = out.offset + j * out.stride;
            for (int i = 0; i < width; i++, p++) {
                int s = src[p], oi = orow + 3 * i;
                if (s < 0) { o[oi] = 0; o[oi + 1] = 0; o[oi + 2] = 0; continue; }
                int sy = s / width, sx = s - sy * width;
                int a = in.offset + sy * in.stride + 3 * sx, b = a + in.stride;
                int ax = frac[p] & 0xFFFF, ay = frac[p] >>> 16;
                for (int c = 0; c < 3; c++) {
                    int top = (d[a + c] & 0xFF) * (256 - ax) + (d[a + 3 + c] & 0xFF) * ax;
                    int bot = (d[b + c] & 0xFF) * (256 - ax) + (d[b + 3 + c] & 0xFF) * ax;
                    o[oi + c] = (byte) ((top * (256 - ay) + bot * ay + 32768) >>> 16);
                }
            }
        }
        return out;
    }

    private void check(int iw, int ih, int ow, int oh) {
        if (iw != width || ih != height || ow != width || oh != height)
            throw new IllegalArgumentException("lens correction is for " + width + "x" + height + " frames, got " + iw + "x" + ih);
    }
}

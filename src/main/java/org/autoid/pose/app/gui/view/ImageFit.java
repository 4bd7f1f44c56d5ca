package org.autoid.pose.app.gui.view;

/**
 * How an image of {@code imageW × imageH} pixels is fitted, ratio preserved and centred, into a
 * {@code viewW × viewH} area: one scale and one offset, so image coordinates (continuous, pixel i
 * spans [i, i+1)) map to view coordinates by {@code x = offsetX + scale·u}. The overlay and the
 * image view both use this one transform, so they agree at any window size.
 */
public record ImageFit(double scale, double offsetX, double offsetY, double imageW, double imageH) {

    public static ImageFit of(double imageW, double imageH, double viewW, double viewH) {
        if (imageW <= 0 || imageH <= 0 || viewW <= 0 || viewH <= 0) return new ImageFit(1, 0, 0, Math.max(imageW, 0), Math.max(imageH, 0));
        double s = Math.min(viewW / imageW, viewH / imageH);
        return new ImageFit(s, (viewW - imageW * s) / 2, (viewH - imageH * s) / 2, imageW, imageH);
    }

    public double x(double u) { return offsetX + scale * u; }
    public double y(double v) { return offsetY + scale * v; }
    public double u(double x) { return (x - offsetX) / scale; }
    public double v(double y) { return (y - offsetY) / scale; }
    public double width() { return imageW * scale; }
    public double height() { return imageH * scale; }
}

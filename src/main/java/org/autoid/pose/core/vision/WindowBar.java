package org.autoid.pose.core.vision;

import org.autoid.pose.core.vision.image.GrayU8;

/**
 * A coarse candidate's filled bar measured again at full resolution (issue 16): the coarse image only
 * says where a marker is; its bar — a few coarse pixels a module — is a rough start for the edge fit,
 * whose profiles span ±0.6 module around it, and a rough start moves the refined corners by a few
 * thousandths of a pixel to a few hundredths (measured: step 2 at 320×240 raised the `nominal` yaw p95
 * from 0.139° to 0.166°). The window around the candidate is already full-resolution gray; labelling it
 * with the scan's threshold and filling the collection under the coarse bar's centre gives the bar the
 * full-resolution pipeline starts from, for a window's worth of labelling.
 *
 * <p>Not thread-safe: the detector's own.
 */
final class WindowBar {
    private final CollectionLabeler labeler = new CollectionLabeler();
    private final PixelCollections pcs = new PixelCollections();
    private final HoleFiller filler = new HoleFiller();
    private static final double ASPECT = 7.0 / 3.0;

    /**
     * The full-resolution bar of the collection in gray's [x0, x1) × [y0, y1) under {@code coarse}'s
     * centre (frame pixels), or null when there is none, it touches the window's border, or it is not
     * bar-shaped like the coarse one (the caller keeps the coarse bar then).
     */
    FilledBar bar(GrayU8 gray, int x0, int y0, int x1, int y1, FilledBar coarse, boolean light, int threshold, double tol) {
        int w = x1 - x0, h = y1 - y0;
        if (w < 8 || h < 8) return null;
        GrayU8 view = new GrayU8(gray.data, w, h, gray.stride, gray.offset + y0 * gray.stride + x0);
        labeler.label(view, light, threshold, null, pcs);
        double cx = coarse.cx() - x0, cy = coarse.cy() - y0;
        int best = -1;
        for (int c = 0; c < pcs.count(); c++) {
            if (pcs.minX(c) > cx || pcs.maxX(c) < cx || pcs.minY(c) > cy || pcs.maxY(c) < cy) continue;
            if (best < 0 || pcs.area(c) > pcs.area(best)) best = c;
        }
        if (best < 0 || pcs.minX(best) <= 0 || pcs.minY(best) <= 0 || pcs.maxX(best) >= w - 1 || pcs.maxY(best) >= h - 1) return null;
        FilledBar b = filler.fill(pcs, best);
        // The same marker as the coarse bar: its size within a fifth, its shape a marker's.
        if (Math.abs(b.length() / coarse.length() - 1) > 0.2 || Math.abs(b.width() / coarse.width() - 1) > 0.3) return null;
        if (Math.abs(b.aspect() / ASPECT - 1) > 1.6 * tol || b.rectangularity() < 0.85 || b.rectangularity() > 1.1 || b.holes() > 3) return null;
        return new FilledBar(b.area(), b.holes(), b.cx() + x0, b.cy() + y0, b.theta(), b.length(), b.width());
    }
}

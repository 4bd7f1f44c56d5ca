package org.autoid.pose.app.gui.view;

import org.autoid.pose.app.gui.model.FrameResult;
import org.autoid.pose.core.geometry.CameraParams;
import org.autoid.pose.core.vision.CollectionLabeler;
import org.autoid.pose.core.vision.FilledBar;
import org.autoid.pose.core.vision.GrayConverter;
import org.autoid.pose.core.vision.HoleFiller;
import org.autoid.pose.core.vision.LensCorrection;
import org.autoid.pose.core.vision.LocalThreshold;
import org.autoid.pose.core.vision.MarkerObservation;
import org.autoid.pose.core.vision.PixelCollections;
import org.autoid.pose.core.vision.Polarity;
import org.autoid.pose.core.vision.ThresholdSelector;
import org.autoid.pose.core.vision.image.GrayU8;
import org.autoid.pose.core.vision.image.RgbU8;

/**
 * The paper's pipeline (Figures 4–8) for one frame, as images for the teaching view: lens
 * corrected, gray, histogram with its threshold, binary, collections, the marker's filled bar with
 * its moments, and the bit reading. Built off the FX thread by re-running the core kernels on the
 * frame; one builder per thread (it reuses the kernels' buffers).
 */
public final class PipelineTrace {

    /** The stages of one frame. {@code marker}, {@code bar} are null when no marker was found. */
    public record Trace(RgbU8 lensCorrected, RgbU8 gray, int[] histogram, ThresholdSelector.Choice threshold,
                        boolean light, boolean local, RgbU8 binary, RgbU8 collections, int collectionCount,
                        RgbU8 filled, FilledBar bar, MarkerObservation marker) {}

    private final CollectionLabeler labeler = new CollectionLabeler();
    private final PixelCollections pcs = new PixelCollections();
    private final HoleFiller filler = new HoleFiller();
    private final LocalThreshold localThreshold = new LocalThreshold();
    private LensCorrection lens;
    private CameraParams lensFor;

    public Trace build(FrameResult fr) {
        RgbU8 f = fr.frame();
        CameraParams cam = fr.camera();
        RgbU8 corrected = null;
        if (cam.width() == f.width && cam.height() == f.height) {
            if (!cam.equals(lensFor)) { lens = new LensCorrection(cam); lensFor = cam; }
            corrected = lens.apply(f, new RgbU8(f.width, f.height));
        }
        GrayU8 g = new GrayU8(f.width, f.height);
        int[] hist = new int[256];
        GrayConverter.convert(f, g, hist);
        ThresholdSelector.Choice choice = ThresholdSelector.select(hist);

        MarkerObservation m = fr.pose().marker() != null ? fr.pose().marker()
                : fr.detection() != null && fr.detection().found() ? fr.detection().markers().get(0) : null;
        boolean light = m == null || m.polarity() != Polarity.DARK;
        boolean useLocal = m != null ? m.threshold() == ThresholdSelector.Method.LOCAL : fr.detection() != null && fr.detection().usedLocal();
        LocalThreshold lt = null;
        if (useLocal) {
            localThreshold.compute(g, LocalThreshold.tileFor(g.width, g.height), choice.value(), 40);
            lt = localThreshold;
        }
        labeler.label(g, light, choice.value(), lt, pcs);

        RgbU8 binary = new RgbU8(f.width, f.height), coll = new RgbU8(f.width, f.height), filled = new RgbU8(f.width, f.height);
        int target = m == null ? -1 : collectionAt(m.u(), m.v(), f.width * f.height);
        for (int c = 0; c < pcs.count(); c++) {
            int rgb = labelColour(c);
            for (int r = pcs.firstRun(c); r >= 0; r = pcs.nextRun(r)) {
                int y = pcs.runY(r);
                for (int x = pcs.runStart(r); x <= pcs.runEnd(r); x++) {
                    binary.set(x, y, 255, 255, 255);
                    coll.set(x, y, rgb >> 16 & 0xFF, rgb >> 8 & 0xFF, rgb & 0xFF);
                    if (c == target) filled.set(x, y, 255, 255, 255);
                    else filled.set(x, y, 60, 60, 60);
                }
            }
        }
        FilledBar bar = null;
        if (target >= 0) {
            bar = filler.fill(pcs, target);
            fillHoles(filled, target);
        }
        return new Trace(corrected, grayToRgb(g), hist.clone(), choice, light, useLocal, binary, coll, pcs.count(), filled, bar, m);
    }

    /** The collection whose bounding box holds (u, v), the largest if several (the marker's bar). */
    private int collectionAt(double u, double v, int frameArea) {
        int best = -1;
        for (int c = 0; c < pcs.count(); c++) {
            if (pcs.area(c) > frameArea / 4) continue;
            if (u >= pcs.minX(c) && u <= pcs.maxX(c) + 1 && v >= pcs.minY(c) && v <= pcs.maxY(c) + 1
                    && (best < 0 || pcs.area(c) > pcs.area(best))) best = c;
        }
        return best;
    }

    /** Marks the holes of collection c (background pixels inside it, row-wise between its runs) in orange. */
    private void fillHoles(RgbU8 img, int c) {
        for (int r = pcs.firstRun(c); r >= 0; r = pcs.nextRun(r)) {
            int y = pcs.runY(r), end = pcs.runEnd(r);
            // the next run of the same row, if any, bounds a gap that may be a hole
            int next = Integer.MAX_VALUE;
            for (int q = pcs.firstRun(c); q >= 0; q = pcs.nextRun(q)) {
                if (pcs.runY(q) == y && pcs.runStart(q) > end && pcs.runStart(q) < next) next = pcs.runStart(q);
            }
            if (next == Integer.MAX_VALUE) continue;
            for (int x = end + 1; x < next; x++) img.set(x, y, 255, 160, 40);
        }
    }

    static int labelColour(int c) {
        float hue = (c * 0.618034f) % 1f;
        java.awt.Color col = java.awt.Color.getHSBColor(hue, 0.75f, 1f);
        return col.getRGB() & 0xFFFFFF;
    }

    static RgbU8 grayToRgb(GrayU8 g) {
        RgbU8 out = new RgbU8(g.width, g.height);
        for (int y = 0; y < g.height; y++) {
            int s = g.index(0, y), o = out.index(0, y);
            for (int x = 0; x < g.width; x++, o += 3) {
                byte v = g.data[s + x];
                out.data[o] = v; out.data[o + 1] = v; out.data[o + 2] = v;
            }
        }
        return out;
    }
}

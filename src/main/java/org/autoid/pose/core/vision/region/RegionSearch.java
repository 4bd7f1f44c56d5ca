package org.autoid.pose.core.vision.region;

import org.autoid.pose.core.vision.DetectionResult;
import org.autoid.pose.core.vision.DetectorConfig;
import org.autoid.pose.core.vision.MarkerDetector;
import org.autoid.pose.core.vision.MarkerFollower;
import org.autoid.pose.core.vision.MarkerObservation;
import org.autoid.pose.core.vision.ThresholdSelector;
import org.autoid.pose.core.vision.image.RgbU8;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.Comparator;
import java.util.List;

/**
 * Live detection that reads only where markers are expected: each {@link SearchHint} of the
 * predictor is searched in a square of the frame around it (the same detector, on a view of the
 * frame's pixels, results moved back to frame coordinates). The whole frame is searched every
 * {@code fullFrameEvery} frames, when nothing is expected, and in the same frame whenever an
 * expected marker is not found in its region — so a newly arrived box waits at most
 * {@code fullFrameEvery} frames, and a lost one is looked for at once. docs/performance.md.
 *
 * <p>Not thread-safe: one per detection thread.
 */
public final class RegionSearch {
    /** The station's default: the whole frame every 15th frame (half a second at 30 frames/s). */
    public static final int DEFAULT_FULL_FRAME_EVERY = 15;
    /** Region edges are rounded up to this, so the region detector's buffers keep their size from frame to frame. */
    private static final int QUANTUM = 16;

    private final MarkerDetector full, region;
    private final MarkerPredictor predictor;
    private final int fullFrameEvery;
    private int sinceFull = Integer.MAX_VALUE / 2;
    private boolean wholeNext;
    private boolean lastWasRegions;
    // Issue 16, tracked frames: each expected marker is first followed from its last corners (MarkerFollower); the region's
    // full search runs only where the follower cannot vouch for it.
    private final MarkerFollower follower = new MarkerFollower();
    private boolean follow = true;
    private List<MarkerObservation> lastMarkers = List.of(), prevMarkers = List.of();
    private ThresholdSelector.Choice lastThreshold;
    private int followed;
    // A tracked frame's work space: the markers and rejections before the result copies them, its stage times, the square searched.
    private final List<MarkerObservation> found = new ArrayList<>();
    private final List<DetectionResult.Rejection> rejections = new ArrayList<>();
    private final long[] nanos = new long[DetectionResult.STAGES.length];
    private final int[] sq = new int[3];
    private static final Comparator<MarkerObservation> BEST_FIRST = Comparator.comparingDouble(MarkerObservation::quality).reversed();

    public RegionSearch(DetectorConfig cfg, MarkerPredictor predictor, int fullFrameEvery) {
        if (fullFrameEvery < 1) throw new IllegalArgumentException("full-frame interval must be at least 1 frame, not " + fullFrameEvery);
        this.full = new MarkerDetector(cfg);
        this.region = new MarkerDetector(cfg);
        this.predictor = predictor;
        this.fullFrameEvery = fullFrameEvery;
    }

    /** Searching around the last frame's markers. */
    public RegionSearch(DetectorConfig cfg, int fullFrameEvery) { this(cfg, new LastDetections(), fullFrameEvery); }

    public int fullFrameEvery() { return fullFrameEvery; }

    /** Whether the last {@link #detect} searched only the predicted regions (a tracked frame). */
    public boolean lastWasRegions() { return lastWasRegions; }

    /** Where markers are expected in the next frame (the predictor's hints): what a {@link ChangeDetector} leaves aside. */
    public List<SearchHint> expected() { return predictor.predict(); }

    /**
     * The next {@link #detect} searches the whole frame: a tag has arrived whose box no track holds
     * yet, and its marker, wherever it is, must not wait for the next whole frame (issue 13: bound
     * within 3 frames of the arrival's read).
     */
    public void searchWholeFrameNext() { wholeNext = true; }

    /** Whether tracked frames first follow each expected marker from its last corners ({@link MarkerFollower}; default on). */
    public RegionSearch following(boolean on) { follow = on; return this; }

    /** How many markers of the last {@link #detect} the follower gave (0 on a whole frame). */
    public int lastFollowed() { return followed; }

    public DetectionResult detect(RgbU8 frame) {
        List<SearchHint> hints = predictor.predict();
        DetectionResult r = null;
        if (!hints.isEmpty() && sinceFull + 1 < fullFrameEvery && !wholeNext) r = searchRegions(frame, hints);
        wholeNext = false;
        lastWasRegions = r != null;
        if (r == null) {
            // every marker in view: a coarse first level returns once it has found some, and a box of a smaller class
            // put down beside larger ones was then not seen for seconds (640x480, step 4: 268 and 305 frames)
            r = full.detectEveryMarker(frame);
            sinceFull = 0;
        } else sinceFull++;
        predictor.observe(r);
        prevMarkers = lastMarkers;
        lastMarkers = r.markers();
        lastThreshold = r.threshold();
        return r;
    }

    /** Every hint's region; null as soon as one holds no marker (lost: the caller searches the whole frame). */
    private DetectionResult searchRegions(RgbU8 frame, List<SearchHint> hints) {
        // Issue 16: a tracked frame builds only its result; the lists, the stage times and the square are this search's own,
        // reused (the result copies what it keeps), and no iterator or comparator is made.
        List<MarkerObservation> found = this.found;
        List<DetectionResult.Rejection> rej = this.rejections;
        long[] nanos = this.nanos;
        found.clear();
        rej.clear();
        Arrays.fill(nanos, 0);
        DetectionResult first = null;
        int candidates = 0;
        boolean usedLocal = false;
        followed = 0;
        for (int hi = 0, hn = hints.size(); hi < hn; hi++) {
            SearchHint h = hints.get(hi);
            square(h, frame.width, frame.height, sq);
            int x0 = sq[0], y0 = sq[1], side = sq[2];
            long t = System.nanoTime();
            MarkerObservation f = follow ? follow(frame, h, x0, y0, side) : null;
            nanos[3] += System.nanoTime() - t;
            if (f != null) {
                followed++;
                if (!duplicate(found, f)) found.add(f);
                continue;
            }
            RgbU8 view = new RgbU8(frame.data, side, side, frame.stride, frame.index(x0, y0));
            DetectionResult d = region.detect(view);
            if (!d.found()) return null;
            if (first == null) first = d;
            candidates += d.candidates();
            usedLocal |= d.usedLocal();
            long[] n = d.stageNanos();
            for (int i = 0; i < nanos.length && i < n.length; i++) nanos[i] += n[i];
            for (MarkerObservation m : d.markers()) {
                MarkerObservation moved = shifted(m, x0, y0);
                if (!duplicate(found, moved)) found.add(moved);
            }
            for (DetectionResult.Rejection x : d.rejections()) rej.add(new DetectionResult.Rejection(x.u() + x0, x.v() + y0, x.reason()));
        }
        if (found.size() > 1) found.sort(BEST_FIRST);
        return new DetectionResult(found, first != null ? first.threshold() : lastThreshold, usedLocal, candidates, rej, nanos);
    }

    /**
     * The last frame's marker this hint expects (the nearest within its radius), followed into this frame: first where
     * its motion over the last two frames puts it (or where the hint moved it, for a predictor that predicts), then where
     * it was. Null when there is none or the follower cannot vouch for it.
     */
    private MarkerObservation follow(RgbU8 frame, SearchHint h, int x0, int y0, int side) {
        MarkerObservation m = nearest(lastMarkers, h.u(), h.v(), h.radiusPx(), null);
        if (m == null) return null;
        double du = h.u() - m.u(), dv = h.v() - m.v(), turn = 0;
        if (Math.abs(du) + Math.abs(dv) < 0.05 * m.modulePx()) {
            // The hint is where the marker was (LastDetections): constant velocity and turn from the frame before.
            MarkerObservation p = nearest(prevMarkers, m.u(), m.v(), 2 * m.modulePx(), m);
            if (p != null) {
                du = m.u() - p.u();
                dv = m.v() - p.v();
                turn = turn(p, m);
            }
        }
        MarkerObservation f = follower.follow(frame, m, du, dv, turn, x0, y0, x0 + side, y0 + side);
        if (f == null && (du != 0 || dv != 0 || turn != 0)) f = follower.follow(frame, m, 0, 0, 0, x0, y0, x0 + side, y0 + side);
        return f;
    }

    /** Most a marker is expected to turn between two frames; a larger turn is not extrapolated (the follower's last-position try decides). */
    private static final double MAX_TURN_DEG = 20;

    /**
     * How far the marker turned from {@code p} to {@code m}, as the follower's turn (radians, clockwise on screen:
     * {@link MarkerObservation#angleImgDeg} is counter-clockwise); 0 beyond {@link #MAX_TURN_DEG}.
     */
    static double turn(MarkerObservation p, MarkerObservation m) {
        double d = m.angleImgDeg() - p.angleImgDeg();
        d -= 360 * Math.floor((d + 180) / 360);
        return Math.abs(d) > MAX_TURN_DEG ? 0 : -Math.toRadians(d);
    }

    /** The marker of {@code ms} nearest (u, v) within r; with {@code like}, only one with its side and bits. */
    private static MarkerObservation nearest(List<MarkerObservation> ms, double u, double v, double r, MarkerObservation like) {
        MarkerObservation best = null;
        double bestD = r * r;
        for (int i = 0; i < ms.size(); i++) {
            MarkerObservation m = ms.get(i);
            if (like != null && (m.side() != like.side() || m.polarity() != like.polarity())) continue;
            double du = m.u() - u, dv = m.v() - v, d = du * du + dv * dv;
            if (d < bestD) { bestD = d; best = m; }
        }
        return best;
    }

    /** Overlapping regions find the same marker twice: the same side within a module of the same centre. */
    private static boolean duplicate(List<MarkerObservation> found, MarkerObservation m) {
        for (int i = 0, n = found.size(); i < n; i++) {
            MarkerObservation f = found.get(i);
            if (f.side() == m.side() && Math.hypot(f.u() - m.u(), f.v() - m.v()) < m.modulePx()) return true;
        }
        return false;
    }

    static MarkerObservation shifted(MarkerObservation m, int dx, int dy) {
        double[] k = m.corners();
        for (int i = 0; i < k.length; i += 2) { k[i] += dx; k[i + 1] += dy; }
        return new MarkerObservation(m.side(), m.u() + dx, m.v() + dy, m.angleImgDeg(), k, m.modulePx(), m.quality(), m.polarity(),
                m.threshold(), m.bits(), m.edgeRmsPx());
    }

    /**
     * The square of the frame searched for a hint, {x0, y0, side}: the hint's circle, its side rounded
     * up to {@link #QUANTUM}, inside the frame. Nothing outside it is read on a tracked frame.
     */
    static int[] square(SearchHint h, int width, int height) { return square(h, width, height, new int[3]); }

    /** {@link #square(SearchHint, int, int)} into {@code out}. */
    private static int[] square(SearchHint h, int width, int height, int[] out) {
        int side = Math.min(Math.min(width, height), roundUp((int) Math.ceil(2 * h.radiusPx())));
        out[0] = clamp((int) Math.round(h.u() - side / 2.0), width - side);
        out[1] = clamp((int) Math.round(h.v() - side / 2.0), height - side);
        out[2] = side;
        return out;
    }

    private static int roundUp(int n) { return (n + QUANTUM - 1) / QUANTUM * QUANTUM; }

    private static int clamp(int v, int max) { return Math.max(0, Math.min(max, v)); }
}

package org.autoid.pose.core.vision;

import org.autoid.pose.core.vision.image.GrayU8;
import org.autoid.pose.core.vision.image.RgbU8;

import org.autoid.pose.core.vision.DetectionResult.Rejection;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;

/**
 * Finds side markers (marker.md) in a frame with the paper's pipeline (§4): gray + histogram,
 * threshold, pattern isolation, pattern localization, angle, side identification — plus a
 * sub-pixel edge fit of the outer rectangle, and, for markers whose edges are blurred, side and
 * corners from a blur model ({@link BlurModelReader}). Returns every marker that passes all checks, ranked
 * by quality; the caller (the pose solver) decides which is the box's up side.
 *
 * <p>Lens distortion is not removed from the frame here: the camera model undistorts the refined
 * corners exactly, which gives the same pose for a fraction of the cost (see docs/vision.md).
 * Not thread-safe: one detector per thread; buffers are reused across frames of the same size.
 */
public final class MarkerDetector {
    private static final double ASPECT = 7.0 / 3.0;
    private static final int MAX_REJECTIONS = 32;
    /**
     * Edges at least this wide (ramp-equivalent; in modules, and in pixels) mark a blurred marker
     * worth the blur model: sharp edges measure 2–2.4 px (pixel and optics), 0.5 module at 4.4 px.
     */
    private static final double BLURRED_EDGE_MODULES = 0.6, BLURRED_EDGE_PX = 2.6;

    private final DetectorConfig cfg;
    private final CollectionLabeler labeler = new CollectionLabeler();
    private final PixelCollections pcs = new PixelCollections();
    private final HoleFiller filler = new HoleFiller();
    private final EdgeRefiner refiner = new EdgeRefiner();
    private final SideReader reader = new SideReader();
    private final WashedEdgeFit washedFit = new WashedEdgeFit(refiner);
    private final BlurModelReader blurReader = new BlurModelReader();
    /** A blur reading that failed in this frame: where, for which polarity, why, and whether it contradicted the cells. */
    private static final class BlurFailure {
        private double cx, cy;
        private boolean light, contradicts;
        private final Reason why = new Reason();

        double cx() { return cx; }
        double cy() { return cy; }
        boolean light() { return light; }
        Reason why() { return why; }
        boolean contradicts() { return contradicts; }
    }
    /** This frame's failed blur readings: slots of {@link #blurFailurePool} (the detector's own, reused). */
    private final List<BlurFailure> blurFailures = new ArrayList<>(), blurFailurePool = new ArrayList<>();

    /** A failed blur reading at (cx, cy) for {@link #blurFailures}: a free pooled slot, the reader's reason copied into it. */
    private BlurFailure blurFailure(double cx, double cy, boolean light, Reason why, boolean contradicts) {
        if (blurFailurePool.size() == blurFailures.size()) blurFailurePool.add(new BlurFailure());
        BlurFailure f = blurFailurePool.get(blurFailures.size());
        f.cx = cx; f.cy = cy; f.light = light; f.contradicts = contradicts;
        f.why.copy(why);
        return f;
    }
    private final LocalThreshold local = new LocalThreshold();
    private final RectangleProposer proposer = new RectangleProposer();
    private final ThreeEdges threeEdges = new ThreeEdges();
    /**
     * A marker-sized collection the paper's pipeline could not make a marker of (full-resolution
     * bounding box, inclusive): where the second candidate path looks.
     */
    private static final class Proposal {
        private int x0, y0, x1, y1;
        private boolean light;

        Proposal set(int x0, int y0, int x1, int y1, boolean light) {
            this.x0 = x0; this.y0 = y0; this.x1 = x1; this.y1 = y1; this.light = light;
            return this;
        }

        int x0() { return x0; }
        int y0() { return y0; }
        int x1() { return x1; }
        int y1() { return y1; }
        boolean light() { return light; }
    }
    /** This frame's proposals, slots of {@link #proposalPool} (the detector's own, reused from frame to frame). */
    private final List<Proposal> proposals = new ArrayList<>(), proposalPool = new ArrayList<>();
    /**
     * Rectangles read per proposal (best per unit edge length first). A large highlight at a corner
     * or a long edge makes the projections' strongest pairs the frame band's end or a cell group;
     * the marker's own rectangle then ranks lower (`highlight` at 640×480: 18 of 500 missed with 4, 3 with 8).
     */
    private static final int MAX_PROPOSALS = 24, HYPOTHESES = 8;
    /** Largest edge-fit RMS (px) of a rectangle read with the overexposure waiver (the readings it wins: 0.02–0.09 px). */
    static final double WAIVER_RMS_PX = 0.2;
    /**
     * Set while the new paths run (glare threshold ladder, second candidate path): their markers
     * must also show a clear quiet zone on three sides and a module of at least {@link #NEW_PATH_MIN_MODULE_PX}.
     */
    private boolean newPath;
    /** The frame's histogram shows light at clipping: the edge fit and the cell reader run their glare guards. */
    private boolean glareInView;
    /** The frame has pixels clipped at 255: the cell reader checks light-reading cells against the light ceiling. */
    private boolean clipInView;
    /** Below 3.5 px a 7:3 box of light strokes (table text at 640×480) reads as a marker too easily. */
    private static final double NEW_PATH_MIN_MODULE_PX = 3.5;
    private final int[] hist = new int[256];
    // Work space of the gray and threshold kernels, kept so a frame allocates only its result.
    private final int[] histScratch = new int[GrayConverter.SCRATCH];
    private final double[] thresholdWork = new double[ThresholdSelector.WORK];
    private final double[] homographyWork = new double[Homography.WORK];
    private GrayU8 gray;
    /** The coarse images of the levels searched (index 0: the coarsest), kept from frame to frame. */
    private final GrayU8[] coarse = new GrayU8[2];
    /** Set while scanning a coarse image: candidates are refined on this frame's full-resolution gray. */
    private RgbU8 fineFrame;
    /** Frame pixels per coarse pixel while {@link #fineFrame} is set, else 1. */
    private int coarseStep = 1;
    private static final int COARSE_MIN_WIDTH = 640;
    /**
     * From 1280 px wide the coarsest image is about this wide: 1280×720 is searched at step 6,
     * 1920×1080 at 9, so the paper rig's 5 mm module is ≈ 2.9 coarse pixels (found from 2.2 up).
     * Narrower frames: {@link #STEP_VGA}. (n16's step 4 measured the bar again at full resolution,
     * which cost back its gain, and read one wrong side in 500 highlight-cells scenes;
     * docs/performance.md, "Third pass" and "Fourth pass".)
     */
    private static final int COARSE_WIDTH = 213, COARSE_MIN_WIDTH_STEPPED = 1280;
    /**
     * Issue 16 (p16w): frames from 640 to 1279 px wide are searched first at step 4 (640×480: a 160×120
     * image, the paper rig's module ≈ 2.2 coarse pixels) as a plain scan, then at step 2 exactly as
     * before, then at full resolution; frames from 320 px (320×240) first at step 2 as a plain scan, then
     * at full resolution exactly as before. A candidate of these levels is refined with the second pass
     * laid out from the first's rectangle ({@link EdgeRefiner#refineFromCoarse}), and a level hands the
     * frame on when light at clipping lies in its histogram or in a candidate's full-resolution window.
     * {@code STEP_VGA = 2} and {@code COARSE_MIN_WIDTH_QVGA = 640} give back the searches of before.
     */
    static final int STEP_VGA = 4, COARSE_MIN_WIDTH_QVGA = 320;
    /** Light at or next to clipping (as {@link #glare}): a plain-scan level's window with such a pixel hands the frame on. */
    private static final int GLARE_LEVEL = 245;
    /** Set while a plain-scan level (no glare paths) runs. */
    private boolean plainLevel;
    /** A plain-scan level met light at clipping in a candidate's window: it stops, and the next level searches the frame. */
    private boolean handOn;
    /**
     * How far beyond the marker's rectangle (modules) the full-resolution readers look, at most:
     * the edge fit ±0.6 module around each edge and its glare guard 1 module out, the cell reader's
     * quiet zone samples at ±2.25 (0.75 beyond the long edges), the blur model's region ±4 × ±2.2,
     * the new paths' quiet zone ½ module out. A reader that looks farther must grow this:
     * {@code CoarseWindowTest} fails when a reading differs from one on the whole frame's gray.
     */
    static final double WINDOW_MODULES = 1.5;

    public MarkerDetector() { this(DetectorConfig.defaults()); }

    public MarkerDetector(DetectorConfig cfg) {
        this.cfg = cfg;
        this.polarityOrder = cfg.polarity() == Polarity.AUTO ? new Polarity[] {Polarity.LIGHT, Polarity.DARK} : new Polarity[] {cfg.polarity()};
    }

    /** The polarities scanned, in order (not modified), and the ranking of a frame's markers: made once, not per frame. */
    private final Polarity[] polarityOrder;

    public DetectorConfig config() { return cfg; }

    /** The gray image of the last colour frame (valid until the next call). */
    public GrayU8 lastGray() { return gray; }

    /** The histogram of the last frame (valid until the next call). */
    public int[] lastHistogram() { return hist; }

    public DetectionResult detect(RgbU8 frame) {
        search(frame);
        return result();
    }

    /**
     * As {@link #detect(RgbU8)}, into the caller's {@code into} (returned), which is overwritten: no allocation at all in
     * steady state (issue 16). For a caller that reads each frame's outcome and lets it go; one that keeps it or passes it
     * to another thread takes {@link ReusableDetection#toResult()} or {@link #detect(RgbU8)}.
     */
    public ReusableDetection detect(RgbU8 frame, ReusableDetection into) {
        search(frame);
        return fill(into);
    }

    /** As {@link #detectEveryMarker(RgbU8)}, into the caller's {@code into}: see {@link #detect(RgbU8, ReusableDetection)}. */
    public ReusableDetection detectEveryMarker(RgbU8 frame, ReusableDetection into) {
        begin(frame);
        atFullResolution(frame);
        return fill(into);
    }

    /**
     * The search of {@link #detect(RgbU8)}; what it found is left in the detector's own state (the level's markers,
     * threshold, rejections, the frame's stage times) for {@link #result} to hand out.
     */
    private void search(RgbU8 frame) {
        begin(frame);
        int first = firstCoarseStep(frame.width, frame.height);
        if (first > 0) {
            // Coarsest first (step 4 at 640 px, ≈ width / 213 from 1280 px); nothing there, or glare in view → step 2;
            // then full resolution. Below 640 px step 2 is the plain first level, glare and the rest left to full resolution.
            boolean large = frame.width >= COARSE_MIN_WIDTH && frame.height >= COARSE_MIN_WIDTH * 3 / 4;
            for (int level = 0, step = first; level < 2; level++, step = 2) {
                boolean found = detectCoarse(frame, level, step, step == 2 && large);
                addLevelNanos();
                lastStep = step;
                if (found) return;
                proposals.clear(); // the next level finds them again, in its own pixels
                if (step == 2) break;
            }
        }
        atFullResolution(frame);
    }

    /**
     * Every marker in view, searched at full resolution only: no coarse level that returns once it has found some.
     * For a calibration sheet and for the station's whole frames, where every marker counts (a step-4 first level at
     * 640×480 found one of a tilted sheet's markers and stopped, and missed a smaller box beside larger ones).
     */
    public DetectionResult detectEveryMarker(RgbU8 frame) {
        begin(frame);
        atFullResolution(frame);
        return result();
    }

    /**
     * Every pass at full resolution, whatever an earlier pass found: the tile thresholds run, and the
     * second candidate path looks at every marker-sized collection the first could not make a marker
     * of, even where the global threshold found a marker (issue 12, q12). For a caller that knows the
     * markers found are not the one it looks for ({@code PoseFinder}: none has the box's module): the
     * first search returns with the first marker it reads, and in a cluttered view that can be a
     * second box's while this box's marker, merged with a soft halo and a light table into one
     * collection at the global threshold, or not isolated at a coarse level, was never looked at.
     * Costs a full-resolution search with every fallback; frames whose marker the first search reads never pay it.
     */
    public DetectionResult detectThoroughly(RgbU8 frame) {
        begin(frame);
        thorough = true;
        try {
            atFullResolution(frame);
            return result();
        } finally { thorough = false; }
    }

    /**
     * With glare in view, how much a refined rectangle's opposite edges may differ in length (the larger relative
     * difference of the two pairs). The rigs' perspective (tilt up to 20°, a 35 mm marker 0.5 m away) makes them
     * differ by a few per cent; a halo at a corner that pulled one corner out by most of a module made the short
     * edges differ by 56–66 % and the cells read another side (q12: out-of-sample wrong sides at seed 13, 640×480).
     */
    static final double OPPOSITE_EDGES = 0.5;

    /**
     * Least quality of a marker read through the tile thresholds, which see the table's texture as well as a marker:
     * out of sample one empty table (seed 31, 640×480, #353) gave a "marker" of module 2.24 px at quality 0.12 there,
     * while no true marker of any suite read through them had a quality below 0.3 (docs/accuracy.md, session 7).
     */
    static final double MIN_LOCAL_QUALITY = 0.25;

    private static double oppositeEdgesDiffer(double[] k) {
        double a = MarkerCorners.dist(k, 0, 1), b = MarkerCorners.dist(k, 3, 2), c = MarkerCorners.dist(k, 0, 3), d = MarkerCorners.dist(k, 1, 2);
        return Math.max(Math.max(a, b) / Math.min(a, b), Math.max(c, d) / Math.min(c, d)) - 1;
    }

    /** Set during {@link #detectThoroughly}: a marker found does not end the search. */
    private boolean thorough;

    /** A new frame: last frame's blur failures and proposals forgotten, its stage times zero, the gray image sized to it. */
    private void begin(RgbU8 frame) {
        forgetBlurFailures();
        proposals.clear();
        java.util.Arrays.fill(frameNanos, 0);
        if (gray == null || gray.width != frame.width || gray.height != frame.height) gray = new GrayU8(frame.width, frame.height);
    }

    /** The paper's pipeline on the whole frame's full-resolution gray (§4.1–4.6). */
    private void atFullResolution(RgbU8 frame) {
        lastStep = 1;
        long t0 = System.nanoTime();
        GrayConverter.convert(frame, gray, hist);
        detectGray(gray, System.nanoTime() - t0);
        addLevelNanos();
    }

    /** The step of the level whose search gave the last colour frame's result (1: full resolution). */
    private int lastStep = 1;

    int lastLevelStep() { return lastStep; }

    /** The step of the coarsest level searched in a frame of this size (frames of 320×240 and more; 0: none). */
    static int firstCoarseStep(int width, int height) {
        if (width >= COARSE_MIN_WIDTH && height >= COARSE_MIN_WIDTH * 3 / 4)
            return width < COARSE_MIN_WIDTH_STEPPED ? STEP_VGA : Math.max(2, Math.min(width / COARSE_WIDTH, height / 120));
        return width >= COARSE_MIN_WIDTH_QVGA && height >= COARSE_MIN_WIDTH_QVGA * 3 / 4 ? 2 : 0;
    }

    /** The frame's stage times: those of every level searched for its result. */
    private void addLevelNanos() {
        for (int i = 0; i < frameNanos.length; i++) frameNanos[i] += levelNanos[i];
    }

    /**
     * Coarse to fine, for frames of 640 px and more: search a decimated gray image (every step-th
     * pixel of every step-th row), then convert to full-resolution gray only in a window around each
     * candidate and refine and read it there as usual. Sub-pixel results come from the
     * full-resolution pixels; the coarse image only says where to look. Nothing found → the caller
     * runs the next level (step 2), then the full-resolution pipeline, so small markers are not
     * lost. A level coarser than 2 ({@code full} false) runs only the plain scan, and not at all
     * with glare in view: glare's threshold ladder and the second path are left to step 2, which
     * runs them as before.
     */
    private boolean detectCoarse(RgbU8 frame, int level, int step, boolean full) {
        long[] nanos = levelNanos(0);
        long t = System.nanoTime();
        GrayU8 coarse = this.coarse[level];
        if (coarse == null || coarse.width != frame.width / step || coarse.height != frame.height / step)
            this.coarse[level] = coarse = new GrayU8(frame.width / step, frame.height / step);
        GrayConverter.convertDecimated(frame, step, coarse, hist, histScratch);
        nanos[0] += System.nanoTime() - t;
        // Light at clipping, counted in coarse pixels: on a plain-scan level one pixel is enough (at steps 4–9 one is as many
        // frame pixels as three at step 2; at 320×240 step 2 hands any glare to full resolution, which counts every pixel).
        glareInView = glare(coarse, full ? 3 : 1);
        // Glare in view: the threshold ladder and the second path may be needed, and they run at step 2.
        // A plain scan here could find only an unglared marker beside it and end the search (measured:
        // real-light at 640×480 read 33 % instead of 85 % that way), so the frame goes to step 2 as before.
        if (glareInView && !full) return false;
        t = System.nanoTime();
        int[] choice = this.choice;
        ThresholdSelector.select(hist, thresholdWork, choice);
        ThresholdSelector.Method method = ThresholdSelector.method(choice);
        nanos[1] += System.nanoTime() - t;
        usedLocal = false;
        List<Pending> rej = clearedRejections();
        List<MarkerSlot> found = clearedFound();
        int[] candidates = levelCandidates;
        candidates[0] = 0;
        Polarity[] order = polarityOrder;
        fineFrame = frame;
        coarseStep = step;
        plainLevel = !full;
        handOn = false;
        int blurKept = blurFailures.size();
        try {
            for (Polarity p : order) {
                scan(coarse, p, choice[0], null, method, found, rej, candidates, nanos);
                if (!found.isEmpty() || handOn) break;
            }
            if (glareInView && full) glareScans(coarse, order, choice[0], found, rej, candidates, nanos);
        } finally {
            fineFrame = null;
            coarseStep = 1;
            plainLevel = false;
        }
        // A blur reading that failed from a first level's edge fit (below 1280 px) is tried again by the next level, from the
        // fit of its own bar: one motion-blur scene in 1000 at 320×240 read only that way. (No allocation: frames without one pay nothing.)
        if (!full && frame.width < COARSE_MIN_WIDTH_STEPPED && found.isEmpty())
            while (blurFailures.size() > blurKept) blurFailures.remove(blurFailures.size() - 1);
        // Light at clipping in a candidate's window that the coarse samples missed: the glare paths may be needed.
        boolean handedOn = handOn;
        handOn = false;
        if (handedOn) return false;
        // The second path: where nothing was found, or glare is in view (it may hide a marker next to
        // one found). A clean frame with its marker found never runs it: a rejected candidate there
        // is a side face's foreshortened marker.
        if (full && !proposals.isEmpty() && (found.isEmpty() || glareInView)) {
            t = System.nanoTime();
            // The second path reads full-resolution gray: convert around each proposal only.
            for (int i = 0; i < proposals.size(); i++) {
                Proposal pr = proposals.get(i);
                int m = margin(pr);
                GrayConverter.convertRegion(frame, gray, Math.max(0, pr.x0() - m - 2), Math.max(0, pr.y0() - m - 2),
                        Math.min(gray.width, pr.x1() + m + 3), Math.min(gray.height, pr.y1() + m + 3));
            }
            nanos[0] += System.nanoTime() - t;
            t = System.nanoTime();
            secondPath(gray, method, found, rej);
            nanos[3] += System.nanoTime() - t;
        }
        if (found.size() > 1) found.sort(BEST_FIRST);
        return !found.isEmpty();
    }

    /** Detection on a gray frame (the histogram is computed here). */
    public DetectionResult detect(GrayU8 g) {
        forgetBlurFailures();
        proposals.clear();
        java.util.Arrays.fill(frameNanos, 0);
        long t0 = System.nanoTime();
        GrayConverter.histogram(g, hist);
        detectGray(g, System.nanoTime() - t0);
        addLevelNanos();
        return result();
    }

    private void detectGray(GrayU8 g, long grayNanos) {
        long[] nanos = levelNanos(grayNanos);
        List<Pending> rej = clearedRejections();
        List<MarkerSlot> found = clearedFound();
        usedLocal = false;
        if (g.width < 16 || g.height < 8) {
            rej.add(pending(0, 0, reason.of("frame %dx%d is too small to hold a marker").i(g.width).i(g.height)));
            ThresholdSelector.set(choice, 0, ThresholdSelector.Method.OTSU, -1, -1);
            levelCandidates[0] = 0;
            return;
        }
        long t = System.nanoTime();
        int[] choice = this.choice;
        ThresholdSelector.select(hist, thresholdWork, choice);
        ThresholdSelector.Method method = ThresholdSelector.method(choice);
        nanos[1] += System.nanoTime() - t;
        glareInView = glare(g, 3);
        Polarity[] order = polarityOrder;
        int[] candidates = levelCandidates;
        candidates[0] = 0;
        for (Polarity p : order) {
            scan(g, p, choice[0], null, method, found, rej, candidates, nanos);
            if (!found.isEmpty()) break;
        }
        boolean usedLocal = false;
        // Global threshold found nothing: tile thresholds, first min/max (gradients), then mean (shadow edges).
        // Searching thoroughly also where a marker was found: it may not be the one the caller looks for.
        for (int pass = 0; pass < 2 && (found.isEmpty() || thorough) && cfg.localFallback(); pass++) {
            usedLocal = true;
            t = System.nanoTime();
            local.compute(g, LocalThreshold.tileFor(g.width, g.height), choice[0], 40, pass == 1);
            nanos[1] += System.nanoTime() - t;
            for (Polarity p : order) {
                scan(g, p, choice[0], local, ThresholdSelector.Method.LOCAL, found, rej, candidates, nanos);
                if (!found.isEmpty()) break;
            }
        }
        if (glareInView) glareScans(g, order, choice[0], found, rej, candidates, nanos);
        // The second path: where nothing was found, or glare is in view (it may hide a marker next to
        // one found). A clean frame with its marker found never runs it: a rejected candidate there
        // is a side face's foreshortened marker.
        if (!proposals.isEmpty() && (found.isEmpty() || glareInView || thorough)) {
            t = System.nanoTime();
            secondPath(g, method, found, rej);
            nanos[3] += System.nanoTime() - t;
        }
        if (found.size() > 1) found.sort(BEST_FIRST);
        this.usedLocal = usedLocal;
    }

    private void scan(GrayU8 g, Polarity p, int threshold, LocalThreshold lt, ThresholdSelector.Method method,
                      List<MarkerSlot> found, List<Pending> rej, int[] candidates, long[] nanos) {
        boolean light = p == Polarity.LIGHT;
        long t = System.nanoTime();
        labeler.label(g, light, threshold, lt, pcs);
        long t2 = System.nanoTime();
        nanos[2] += t2 - t;
        double minArea = 0.75 * 18 * cfg.minModulePx() * cfg.minModulePx();
        double maxArea = cfg.maxAreaFraction() * g.width * g.height;
        for (int c = 0; c < pcs.count() && !handOn; c++) {
            int a = pcs.area(c);
            if (a < minArea || a > maxArea) continue;
            if (pcs.minX(c) <= 0 || pcs.minY(c) <= 0 || pcs.maxX(c) >= g.width - 1 || pcs.maxY(c) >= g.height - 1) {
                // Glare that reaches the frame's border can carry a whole marker with it into one
                // collection: the second path looks for the marker inside (issue 12, p12).
                if (glareInView) {
                    int holes = filler.fillScratch(pcs, c).holes();
                    if (holes >= 1 && holes <= 24) propose(g, c, light);
                }
                continue;
            }
            // A marker already found (in an earlier pass) is not examined again.
            if (!found.isEmpty()) {
                double sc = coarseStep;
                if (covered(found, sc * pcs.centroidX(c), sc * pcs.centroidY(c))) continue;
            }
            // Cheap shape test on the raw collection before any per-pixel work.
            double[] m = pcs.centralMoments(c, moments);
            FilledBar raw = rawBar.setFromMoments(a, 0, 0, 0, m[0], m[1], m[2]);
            if (raw.aspect() < 1.4 || raw.aspect() > 3.6 || raw.rectangularity() < 0.6 || raw.rectangularity() > 1.15) {
                // Not bar-shaped, but it has holes like a marker's cells: glare may have joined the
                // light frame to something. The second path looks here.
                // With glare in view only those with holes like cells (the fill costs the bounding box);
                // without, only while nothing is found (or searching thoroughly), and unfilled, so a clean frame pays nothing.
                if (glareInView) {
                    int holes = filler.fillScratch(pcs, c).holes();
                    if (holes >= 1 && holes <= 24) propose(g, c, light);
                } else if (found.isEmpty() || thorough) propose(g, c, light);
                continue;
            }
            candidates[0]++;
            MarkerSlot o = examine(g, c, light, method, rej);
            if (o != null) found.add(o);
            else if (glareInView || found.isEmpty() || thorough) propose(g, c, light);
        }
        nanos[3] += System.nanoTime() - t2;
    }

    private MarkerSlot examine(GrayU8 g, int c, boolean light, ThresholdSelector.Method method, List<Pending> rej) {
        FilledBar bar = filler.fillScratch(pcs, c);
        double tol = cfg.aspectTolerance();
        // On the coarse image the shape checks use the coarse bar; the refinement and every
        // reported position use the same bar in full-resolution pixels (coarse pixel centre
        // i + 0.5 is full-resolution pixel s·i, centre s·i + 0.5, s the step).
        int s = coarseStep;
        FilledBar fine = fineFrame == null ? bar
                : fineBar.set(bar.area() * s * s, bar.holes(), s * bar.cx() - (s - 1) / 2.0, s * bar.cy() - (s - 1) / 2.0, bar.theta(),
                        s * bar.length(), s * bar.width());
        // A marker has 1 or 2 holes; blur can close them, so 0 is allowed and the cells decide.
        if (bar.holes() > 3) return reject(rej, fine, reason.of("%d holes (a marker has 1 or 2)").i(bar.holes()));
        if (Math.abs(bar.aspect() / ASPECT - 1) > 1.6 * tol) return reject(rej, fine, reason.of("filled aspect %.2f, not 7:3").d(bar.aspect()));
        if (bar.rectangularity() < 0.85 || bar.rectangularity() > 1.1) return reject(rej, fine, reason.of("filled bar is not a rectangle (%.2f)").d(bar.rectangularity()));
        if (fine.length() / 7 < cfg.minModulePx()) return reject(rej, fine, reason.of("module %.1f px too small").d(fine.length() / 7));
        bar = fine;
        if (fineFrame != null) {
            g = gray;
            // Full-resolution gray only where the refinement and the readers look: the bounding box
            // of every point within WINDOW_MODULES (+ the coarse bar's uncertainty) of the bar's rectangle.
            double grow = WINDOW_MODULES * bar.length() / 7 + 2 * s + 2, cs = Math.abs(Math.cos(bar.theta())), sn = Math.abs(Math.sin(bar.theta()));
            double hx = cs * bar.length() / 2 + sn * bar.width() / 2 + grow, hy = sn * bar.length() / 2 + cs * bar.width() / 2 + grow;
            int wx0 = Math.max(0, (int) (bar.cx() - hx)), wy0 = Math.max(0, (int) (bar.cy() - hy));
            int wx1 = Math.min(gray.width, (int) (bar.cx() + hx) + 1), wy1 = Math.min(gray.height, (int) (bar.cy() + hy) + 1);
            int brightest = GrayConverter.convertRegion(fineFrame, gray, wx0, wy0, wx1, wy1);
            if (plainLevel && brightest >= GLARE_LEVEL) { handOn = true; return null; }
            // Below 1280 px the first level's bar has two coarse pixels a module: the edge fit lays its second pass out anew.
            fromCoarse = gray.width < COARSE_MIN_WIDTH_STEPPED && s > (gray.width < COARSE_MIN_WIDTH ? 1 : 2);
        }
        try {
            return read(g, bar, light, method, rej, false);
        } finally { fromCoarse = false; }
    }

    /** Set while a candidate of a first level below 1280 px is read: its edge fit starts from a bar of two coarse pixels a module. */
    private boolean fromCoarse;

    /** Refines the outer rectangle around a bar hypothesis and reads the cells: a marker, or null with the reason in {@code rej}. */
    private MarkerSlot read(GrayU8 g, FilledBar bar, boolean light, ThresholdSelector.Method method, List<Pending> rej, boolean second) {
        double tol = cfg.aspectTolerance();
        EdgeRefiner.Result edges = fromCoarse ? refiner.refineFromCoarseScratch(g, bar, light, glareInView) : refiner.refineScratch(g, bar, light, glareInView);
        if (edges == null) return reject(rej, bar, reason.of("outer edges not found"));
        double[] k = edges.corners();
        double refinedAspect = MarkerCorners.aspect(k);
        double contrast = Math.abs(edges.fgLevel() - edges.bgLevel()), minContrast = Math.max(10, 0.2 * contrast);
        SideReader.Reading r = null;
        Reason why = readWhy;
        // The print's own light and dark, as its edges measured them: the reader's guard against glare.
        double lightLevel = light ? edges.fgLevel() : edges.bgLevel(), darkLevel = light ? edges.bgLevel() : edges.fgLevel();
        // Under glare, a quad whose opposite edges differ by far more than perspective makes is no rectangle's image: a halo
        // pulled a corner. Refused outright, not guessed from (a three-edge guess through it read a shadowed marker 5° off).
        double skew = glareInView ? oppositeEdgesDiffer(k) : 0;
        if (skew > OPPOSITE_EDGES) return reject(rej, bar, reason.of("opposite edges differ by %.0f %% (no rectangle's image)").d(100 * skew));
        if (Math.abs(refinedAspect / ASPECT - 1) <= tol) {
            Homography h = homography.refit(MarkerCorners.OUTER, k, homographyWork) ? homography : null;
            if (h == null) return reject(rej, bar, reason.of("degenerate corners"));
            reader.ceilingGuard(clipInView);
            // The overexposure waiver lifts glare rules: only on a rectangle its edges fit cleanly (p12;
            // a shadow edge that pulled the fit to 0.37 px RMS read at the coarse level, 1.3 mm off).
            reader.shadowWaiver(edges.rmsPx() <= WAIVER_RMS_PX);
            r = glareInView ? reader.read(g, h, minContrast, light, lightLevel, darkLevel, reading) : reader.read(g, h, minContrast, light, Double.NaN, Double.NaN, reading);
            if (r == null) why.copy(SEEN, reader.lastReason());
            else why.clear();
            // An edge glare washed out was rebuilt at 7:3; the read cells' own transitions place it (docs/vision.md).
            if (r != null && edges.washedEdge() >= 0) {
                double[] k2 = washedFit.fit(g, k, edges.washedEdge(), tentativeColours(r), light);
                Homography h2 = k2 == null ? null : washedHomography.refit(MarkerCorners.OUTER, k2, homographyWork) ? washedHomography : null;
                SideReader.Reading r2 = h2 == null || Math.abs(MarkerCorners.aspect(k2) / ASPECT - 1) > tol ? null
                        : glareInView ? reader.read(g, h2, minContrast, light, lightLevel, darkLevel, washedReading)
                        : reader.read(g, h2, minContrast, light, Double.NaN, Double.NaN, washedReading);
                if (r2 != null && r2.side() == r.side() && r2.reversed() == r.reversed()) {
                    k = k2;
                    refinedAspect = MarkerCorners.aspect(k2);
                    r = r2;
                }
            }
            // Glare over the cells: the blur model would fit the lamp's light as well as the print's.
            if (r == null && (glareInView || reader.lastFailureIsCeiling()) && reader.lastFailureIsGlare()) return reject(rej, bar, why);
        } else why.of("refined aspect %.2f, not 7:3").d(refinedAspect);
        // Issue 12: glare pulled one edge, three are clean: the rectangle from those (ThreeEdges).
        // Without light at clipping (a soft halo) only where the outline passed and the cells failed:
        // a side face's foreshortened marker fails the aspect and never pays for it.
        boolean fromThree = false;
        if (r == null && (glareInView || why.startsWith(SEEN))) {
            reader.ceilingGuard(clipInView);
            // A guessed rectangle is read without the overexposure waiver (p12): with both, a poorer
            // guess could read before the right one (gradient-shadow, seed 7, 640x480: yaw off by 6°).
            reader.shadowWaiver(false);
            ThreeEdges.Completed c = threeEdges.read(g, k, reader, minContrast, light, lightLevel, darkLevel, tol);
            reader.shadowWaiver(true);
            if (c != null) { k = c.corners(); r = c.reading(); refinedAspect = MarkerCorners.aspect(k); fromThree = true; }
        }
        if (fromThree || !blurred(edges, bar)) {
            if (r == null) return reject(rej, bar, why);
        } else {
            // Blur beyond about a module mixes the cells and bends the edge fit; near two modules the
            // cell sampler can even misread. The blur model decides, and gives corners free of the
            // blur's bias; a sampler reading it contradicts is dropped.
            BlurFailure seen = blurTried(bar, light);
            BlurModelReader.Reading b = seen != null ? null : blurReader.readScratch(g, k, minContrast, light);
            if (b == null) {
                if (seen == null) blurFailures.add(seen = blurFailure(bar.cx(), bar.cy(), light, blurReader.lastReason(), blurReader.lastContradicts()));
                Reason bwhy = seen.why();
                boolean contradicts = seen.contradicts();
                if (r == null) return reject(rej, bar, reason.copy(why).and("; ", bwhy));
                if (contradicts) return reject(rej, bar, reason.of("cells read side %d, but ").i(r.side()).and("", bwhy));
                // The model could not fit at all (a shadow edge across the marker, the frame's edge): the cells stand.
            } else {
                if (r != null && (r.side() != b.side() || r.reversed() != b.reversed()))
                    return reject(rej, bar, reason.of("cells read side %d, the blur model side %d").i(r.side()).i(b.side()));
                double a2 = MarkerCorners.aspect(b.corners());
                if (Math.abs(a2 / ASPECT - 1) <= tol) {
                    k = b.corners();
                    refinedAspect = a2;
                    r = blurReading.set(b.side(), b.reversed(), b.bits(), b.margin());
                } else if (r == null) return reject(rej, bar, reason.copy(why).and("; blur model's corners have aspect %.2f, not 7:3").d(a2));
            }
        }
        double[] corners = r.reversed() ? reversed(k) : k;
        if (second || newPath || fromThree) {
            Reason why2 = newPathCheck(g, corners, r.bits(), light, edges);
            if (why2 != null) return reject(rej, bar, why2);
        }
        double[] centre = MarkerCorners.centre(corners, this.centre);
        if (centre == null) return reject(rej, bar, reason.of("diagonals do not cross"));
        double angle = axisAngle(corners, centre);
        double module = MarkerCorners.modulePx(k);
        double shape = Math.max(0, 1 - Math.abs(refinedAspect / ASPECT - 1) / tol);
        double quality = r.margin() * shape * Math.exp(-edges.rmsPx());
        if (method == ThresholdSelector.Method.LOCAL && quality < MIN_LOCAL_QUALITY)
            return reject(rej, bar, reason.of("a weak reading through the tile thresholds (quality %.2f)").d(quality));
        return foundSlot().set(r.side(), centre[0], centre[1], angle, corners, module, quality,
                light ? Polarity.LIGHT : Polarity.DARK, method, r.bits(), edges.rmsPx());
    }

    /**
     * Whether the last histogram shows light at or next to clipping (245–255): glare in view, or an
     * overexposed print. A clean frame has none (the print renders at 230, the paper's white).
     */
    private boolean glare(GrayU8 g, int minPixels) {
        clipInView = hist[255] > 0;
        int n = 0;
        for (int i = 245; i < 256; i++) n += hist[i];
        return n >= minPixels;
    }

    /**
     * With glare in view a highlight can join the light print to a light table at the global
     * threshold (one collection too large to be a candidate). The light class is split again by
     * its own Otsu threshold, clipped pixels left out (they are evidence of nothing), and the
     * dark class likewise for dark prints; both are scanned like the first path.
     */
    private void glareScans(GrayU8 g, Polarity[] order, int threshold, List<MarkerSlot> found,
                            List<Pending> rej, int[] candidates, long[] nanos) {
        for (Polarity p : order) {
            boolean light = p == Polarity.LIGHT;
            // A ladder of thresholds: split the marker's class again, and again, until the print
            // stands apart from a light table, then from lighter things (a hand) the glare touches.
            int t = threshold;
            newPath = true;
            for (int step = 0; step < GLARE_STEPS; step++) {
                int next = light ? ThresholdSelector.otsu(hist, t + 1, 254, histPart) : ThresholdSelector.otsu(hist, 1, t - 1, histPart);
                if (light ? next <= t || next >= 250 : next >= t || next <= 5) break;
                t = next;
                scan(g, p, t, null, ThresholdSelector.Method.OTSU, found, rej, candidates, nanos);
            }
            newPath = false;
        }
    }

    private static final int GLARE_STEPS = 3;

    /**
     * What the new paths ask beyond the first (null = passes). Their rectangles come from edges
     * alone, or from thresholds where a light table no longer frames things, and text or a paper
     * label on a table can hold a marker-like 7:3 box: the module must be at least 3.5 px, the quiet
     * zone clear on two sides at least (glare at a corner covers two), and there of the colour the
     * marker's surround-coloured cells show (marker.md: the dark cells are the face), and the frame
     * band solid.
     */
    private Reason newPathCheck(GrayU8 g, double[] corners, int[] bits, boolean light, EdgeRefiner.Result edges) {
        double module = MarkerCorners.modulePx(corners);
        if (module < NEW_PATH_MIN_MODULE_PX) return reason.of("module %.1f px too small for the glare paths").d(module);
        double[] qz = QuietZone.check(g, corners, light, edges.fgLevel(), edges.bgLevel(), checkHomography, homographyWork, mapped, quietZone);
        if (qz[0] < 2) return reason.of("quiet zone clear on %d sides only (a marker's is clear all round)").i((int) qz[0]);
        Homography h = checkHomography.refit(MarkerCorners.OUTER, corners, homographyWork) ? checkHomography : null;
        if (h == null) return reason.of("degenerate corners");
        double sum = 0;
        int n = 0;
        double[] p = mapped;
        for (int i = 0; i < 5; i++) {
            if (bits[i] != 0) continue;
            h.map(-2 + i, 0, p);
            sum += Bilinear.sample(g, p[0], p[1]);
            n++;
        }
        double cells = sum / n, contrast = Math.abs(edges.fgLevel() - edges.bgLevel());
        // The frame band is a module wide and solid (glyph strokes on a label are thinner): sampled a
        // quarter module in from both its borders, nearly all of it must be print-coloured.
        double level = (edges.fgLevel() + edges.bgLevel()) / 2, sign = light ? 1 : -1;
        int band = 0, printColoured = 0;
        for (double x = -3; x <= 3 + 1e-9; x += 0.5)
            for (double y : BAND_ROWS) {
                h.map(x, y, p);
                double v = Bilinear.sample(g, p[0], p[1]);
                band++;
                if (sign * (v - level) > 0) printColoured++;
            }
        for (double x : BAND_COLUMNS)
            for (double y = -1; y <= 1 + 1e-9; y += 0.5) {
                h.map(x, y, p);
                double v = Bilinear.sample(g, p[0], p[1]);
                band++;
                if (sign * (v - level) > 0) printColoured++;
            }
        if (printColoured < 0.85 * band)
            return reason.of("frame band not solid (%d of %d samples print-coloured)").i(printColoured).i(band);
        if (!(Math.abs(cells - qz[1]) <= 0.3 * contrast))
            return reason.of("surround-coloured cells (%.0f) are not the quiet zone's colour (%.0f)").d(cells).d(qz[1]);
        return null;
    }

    /** Where the frame band is sampled across (rows) and along (columns), in modules. */
    private static final double[] BAND_ROWS = {-1.25, -0.75, 0.75, 1.25}, BAND_COLUMNS = {-3.25, -2.75, 2.75, 3.25};

    /** The five cells in the tentative frame of the refinement (1 = the print's colour). */
    private int[] tentativeColours(SideReader.Reading r) {
        int[] b = r.bits(), c = tentative;
        for (int i = 0; i < 5; i++) c[i] = r.reversed() ? b[4 - i] : b[i];
        return c;
    }

    /** How a rejection starts when the outline was a marker's but its cells could not be read. */
    static final String SEEN = "marker seen, cells unreadable: ";


    /** Remembers collection c (of the image being scanned) for the second path, in full-resolution pixels. */
    private void propose(GrayU8 g, int c, boolean light) {
        if (proposals.size() >= MAX_PROPOSALS) return;
        int s = coarseStep;
        // The next free proposal of the pool (the detector's own, issue 16), kept only if it adds a place.
        if (proposalPool.size() == proposals.size()) proposalPool.add(new Proposal());
        Proposal p = proposalPool.get(proposals.size()).set(pcs.minX(c) * s, pcs.minY(c) * s, pcs.maxX(c) * s + s - 1, pcs.maxY(c) * s + s - 1, light);
        for (int i = 0; i < proposals.size(); i++) {
            Proposal q = proposals.get(i);
            if (q.light() == light && overlapsMostly(p, q)) return;
        }
        proposals.add(p);
    }

    private static boolean overlapsMostly(Proposal a, Proposal b) {
        int ix = Math.min(a.x1(), b.x1()) - Math.max(a.x0(), b.x0()) + 1, iy = Math.min(a.y1(), b.y1()) - Math.max(a.y0(), b.y0()) + 1;
        if (ix <= 0 || iy <= 0) return false;
        double inter = (double) ix * iy, aa = (double) (a.x1() - a.x0() + 1) * (a.y1() - a.y0() + 1), bb = (double) (b.x1() - b.x0() + 1) * (b.y1() - b.y0() + 1);
        // Alike in size too (issue 12, n12r): a marker's own collection inside a large merged one is proposed on its own.
        return inter >= 0.6 * Math.max(aa, bb);
    }

    /** Margin around a proposal's box: the marker may reach beyond a collection that glare broke. */
    private static int margin(Proposal p) { return (int) (0.3 * Math.max(p.x1() - p.x0(), p.y1() - p.y0())) + 3; }

    /**
     * The second candidate path (issue 12): where the paper's pipeline met a marker-sized
     * collection and made nothing of it, rectangles proposed from the region's gradients
     * ({@link RectangleProposer}) are refined and read exactly like the first path's bars. A marker
     * found again (both polarities, several passes) is kept once.
     */
    private void secondPath(GrayU8 g, ThresholdSelector.Method method, List<MarkerSlot> found, List<Pending> rej) {
        for (int i = 0; i < proposals.size(); i++) {
            Proposal p = proposals.get(i);
            double pcx = (p.x0() + p.x1() + 1) / 2.0, pcy = (p.y0() + p.y1() + 1) / 2.0;
            if (covered(found, pcx, pcy)) continue;
            int m = margin(p);
            List<FilledBar> bars = proposer.propose(g, p.x0() - m, p.y0() - m, p.x1() + m + 1, p.y1() + m + 1, p.light(), cfg.minModulePx(), HYPOTHESES);
            for (int b = 0; b < bars.size(); b++) {
                FilledBar bar = bars.get(b);
                if (covered(found, bar.cx(), bar.cy())) break;
                MarkerSlot o = read(g, bar, p.light(), method, rej, true);
                if (o != null) { found.add(o); break; }
            }
        }
    }

    /** Whether (u, v) lies within the outer rectangle of a marker already found. */
    private static boolean covered(List<MarkerSlot> found, double u, double v) {
        for (int i = 0; i < found.size(); i++) {
            MarkerSlot o = found.get(i);
            if (Math.hypot(o.u - u, o.v - v) < 3.5 * o.modulePx) return true;
        }
        return false;
    }

    /**
     * The blur model is costly and a marker is met again in every threshold pass: a failed reading is
     * remembered for the frame by its centre and polarity, and not repeated.
     */
    private void forgetBlurFailures() { blurFailures.clear(); }

    /** A failed blur reading at this place (within half a module) and polarity in this frame, or null. */
    private BlurFailure blurTried(FilledBar bar, boolean light) {
        double near = bar.length() / 14;
        for (int i = 0; i < blurFailures.size(); i++) {
            BlurFailure f = blurFailures.get(i);
            if (f.light() == light && Math.hypot(f.cx() - bar.cx(), f.cy() - bar.cy()) < near) return f;
        }
        return null;
    }

    private MarkerSlot reject(List<Pending> rej, FilledBar bar, Reason why) {
        // A marker seen with unreadable cells is the news of its frame: kept even past the cap.
        if (rej.size() < MAX_REJECTIONS || (why.startsWith(SEEN) && rej.size() < 2 * MAX_REJECTIONS)) rej.add(pending(bar.cx(), bar.cy(), why));
        return null;
    }

    private static boolean blurred(EdgeRefiner.Result edges, FilledBar bar) {
        double w = edges.maxEdgeWidthPx();
        return w >= BLURRED_EDGE_PX && w >= BLURRED_EDGE_MODULES * bar.length() / 7;
    }



    // Issue 16, result construction: a level's lists, candidate count and stage times, the cells' homography, the reversed
    // corners and the centre are the detector's own, reused from level to level and frame to frame (the DetectionResult and
    // the MarkerObservation copy what they keep), so a frame allocates its result, not its bookkeeping.
    private final List<Rejection> resultRejections = new ArrayList<>();
    private final List<MarkerObservation> resultMarkers = new ArrayList<>();
    private final int[] levelCandidates = new int[1];
    private final long[] levelNanos = new long[DetectionResult.STAGES.length];
    private final Homography homography = new Homography();
    private final double[] reversedCorners = new double[8], centre = new double[2];

    // Issue 16 (q16a): a whole frame allocates only the result it returns. The stages' scratch (bars, the edge fit's
    // result, the cell readings, moments, homographies) is the detector's or the stage's own; a level's markers,
    // rejections and proposals are pooled slots, reused from frame to frame; reasons stay unformatted (Reason) until a
    // result asks for them; the threshold is four ints. {@link #result()} makes the DetectionResult of them.
    private final FilledBar rawBar = new FilledBar(), fineBar = new FilledBar();
    private final double[] moments = new double[3], mapped = new double[2];
    private final int[] tentative = new int[5], histPart = new int[256];
    private final double[] quietZone = new double[2];
    private final Homography washedHomography = new Homography(), checkHomography = new Homography();
    private final SideReader.Reading reading = new SideReader.Reading(), washedReading = new SideReader.Reading(),
            blurReading = new SideReader.Reading();
    /** The reason a reading failed (kept through the rest of {@link #read}) and the scratch reason of a rejection. */
    private final Reason readWhy = new Reason(), reason = new Reason();
    /** The last level's threshold ({@link ThresholdSelector#select(int[], double[], int[])}) and whether tile thresholds found its markers. */
    private final int[] choice = new int[ThresholdSelector.CHOICE];
    private boolean usedLocal;
    /** The frame's stage times: every level searched for its result. */
    private final long[] frameNanos = new long[DetectionResult.STAGES.length];

    /** A rejection of the last level, its reason unformatted. */
    private static final class Pending {
        double u, v;
        final Reason why = new Reason();
    }

    private final List<MarkerSlot> levelFound = new ArrayList<>(), foundPool = new ArrayList<>();
    private final List<Pending> levelRejections = new ArrayList<>(), pendingPool = new ArrayList<>();
    private static final Comparator<MarkerSlot> BEST_FIRST = Comparator.comparingDouble((MarkerSlot f) -> f.quality).reversed();

    /** A new level: no markers found yet (their slots free again). */
    private List<MarkerSlot> clearedFound() { levelFound.clear(); return levelFound; }

    /** The next free marker slot (the level's found markers hold the ones before it). */
    private MarkerSlot foundSlot() {
        if (foundPool.size() == levelFound.size()) foundPool.add(new MarkerSlot());
        return foundPool.get(levelFound.size());
    }

    private List<Pending> clearedRejections() { levelRejections.clear(); return levelRejections; }

    /** A rejection at (u, v) for {@link #levelRejections} (a free pooled slot, the reason copied into it). */
    private Pending pending(double u, double v, Reason why) {
        if (pendingPool.size() == levelRejections.size()) pendingPool.add(new Pending());
        Pending p = pendingPool.get(levelRejections.size());
        p.u = u; p.v = v;
        p.why.copy(why);
        return p;
    }

    /**
     * The result of the last search: the last level's markers (best first), threshold, tile-threshold flag, candidates and
     * rejections — those whose outline was a marker's first (they say most about a frame with no marker) — and the frame's
     * stage times. The only allocation of a frame: the result and what it holds.
     */
    private DetectionResult result() {
        List<MarkerObservation> ms = resultMarkers;
        ms.clear();
        for (int i = 0; i < levelFound.size(); i++) ms.add(levelFound.get(i).observation());
        List<Rejection> rs = resultRejections;
        rs.clear();
        for (int seen = 1; seen >= 0; seen--)
            for (int i = 0; i < levelRejections.size(); i++) {
                Pending p = levelRejections.get(i);
                if (p.why.startsWith(SEEN) == (seen == 1)) rs.add(new Rejection(p.u, p.v, p.why.format()));
            }
        DetectionResult r = new DetectionResult(ms, ThresholdSelector.choice(choice), usedLocal, levelCandidates[0], rs, frameNanos);
        ms.clear();
        rs.clear();
        return r;
    }

    /** The same content as {@link #result()}, copied into the caller's reusable one (nothing allocated once its slots exist). */
    private ReusableDetection fill(ReusableDetection into) {
        into.clear();
        for (int i = 0; i < levelFound.size(); i++) {
            MarkerSlot f = levelFound.get(i);
            into.addMarker(f);
        }
        for (int seen = 1; seen >= 0; seen--)
            for (int i = 0; i < levelRejections.size(); i++) {
                Pending p = levelRejections.get(i);
                if (p.why.startsWith(SEEN) == (seen == 1)) into.addRejection(p.u, p.v, p.why);
            }
        into.setFrame(choice, usedLocal, levelCandidates[0], frameNanos);
        return into;
    }

    /** This level's stage times, zero but the gray stage's. */
    private long[] levelNanos(long grayNanos) {
        java.util.Arrays.fill(levelNanos, 0);
        levelNanos[0] = grayNanos;
        return levelNanos;
    }

    /** The corners in the other reading direction (the marker read reversed). */
    private double[] reversed(double[] k) {
        double[] c = reversedCorners;
        c[0] = k[4]; c[1] = k[5]; c[2] = k[6]; c[3] = k[7]; c[4] = k[0]; c[5] = k[1]; c[6] = k[2]; c[7] = k[3];
        return c;
    }

    /**
     * Screen angle (counter-clockwise, degrees) of the marker's axis through the centre. The axis
     * is parallel to the long edges in the world, so in the image it runs from the centre toward
     * their vanishing point; for nearly parallel edges that is their mean direction.
     */
    static double axisAngle(double[] k, double[] c) {
        double dx = (k[2] - k[0]) + (k[4] - k[6]), dy = (k[3] - k[1]) + (k[5] - k[7]);
        // The long edges' lines (homogeneous: cross products of their corners) and their vanishing point, in locals (no arrays a frame).
        double a0 = k[1] - k[3], a1 = k[2] - k[0], a2 = k[0] * k[3] - k[1] * k[2];
        double b0 = k[7] - k[5], b1 = k[4] - k[6], b2 = k[6] * k[5] - k[7] * k[4];
        double v0 = a1 * b2 - a2 * b1, v1 = a2 * b0 - a0 * b2, v2 = a0 * b1 - a1 * b0;
        double scale = Math.hypot(dx, dy);
        if (Math.abs(v2) > 1e-12) {
            double vx = v0 / v2 - c[0], vy = v1 / v2 - c[1];
            double far = Math.hypot(vx, vy);
            if (far < 1e6 * scale && far > scale) {
                double sign = Math.signum(vx * dx + vy * dy);
                dx = sign * vx; dy = sign * vy;
            }
        }
        double deg = Math.toDegrees(Math.atan2(-dy, dx));
        return deg < 0 ? deg + 360 : deg >= 360 ? deg - 360 : deg;
    }

}

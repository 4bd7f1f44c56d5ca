package org.autoid.pose.core.vision;

import java.util.ArrayList;
import java.util.List;

/**
 * What the detector found in one frame, in a caller-owned object that {@link MarkerDetector#detect(
 * org.autoid.pose.core.vision.image.RgbU8, ReusableDetection)} fills in place: the opt-in for a caller that reads a
 * frame's outcome and lets it go (a benchmark loop), so steady state allocates nothing at all (issue 16).
 *
 * <p>The same content as the {@link DetectionResult} {@code detect(frame)} returns — markers best first, threshold,
 * candidates, rejections (seen first), stage times — read by index, without copies. It changes with every frame it is
 * passed to: a caller that keeps a frame's outcome, or hands it to another thread (the tracker, a region search's last
 * markers, the station's frame events), takes {@link #toResult()}, the immutable result, instead. Rejection reasons
 * are formatted only when {@link #rejectionReason} asks. Not thread-safe.
 */
public final class ReusableDetection {
    private static final class Rejected {
        double u, v;
        final Reason why = new Reason();
    }

    private final List<MarkerSlot> markers = new ArrayList<>();
    private final List<Rejected> rejections = new ArrayList<>();
    private int markerCount, rejectionCount, candidates;
    private final int[] threshold = new int[ThresholdSelector.CHOICE];
    private boolean usedLocal;
    private final long[] stageNanos = new long[DetectionResult.STAGES.length];

    public ReusableDetection() {}

    public boolean found() { return markerCount > 0; }

    /** Markers found, best first (as {@link DetectionResult#markers()}). */
    public int markerCount() { return markerCount; }

    public int side(int i) { return marker(i).side; }
    public double u(int i) { return marker(i).u; }
    public double v(int i) { return marker(i).v; }
    public double angleImgDeg(int i) { return marker(i).angleImgDeg; }
    public double modulePx(int i) { return marker(i).modulePx; }
    public double quality(int i) { return marker(i).quality; }
    public double edgeRmsPx(int i) { return marker(i).edgeRmsPx; }
    public Polarity polarity(int i) { return marker(i).polarity; }
    public ThresholdSelector.Method markerThreshold(int i) { return marker(i).method; }
    /** Corner coordinate k (0..7: u0, v0, u1, v1, …, as {@link MarkerObservation#corners()}) of marker i. */
    public double corner(int i, int k) { return marker(i).corners[k]; }
    /** Cell k's bit (0..4, reading order) of marker i. */
    public int bit(int i, int k) { return marker(i).bits[k]; }

    /** Marker i as an observation of its own (a new object: for a caller that keeps one). */
    public MarkerObservation observation(int i) { return marker(i).observation(); }

    public int thresholdValue() { return threshold[0]; }
    public ThresholdSelector.Method thresholdMethod() { return ThresholdSelector.method(threshold); }
    public boolean usedLocal() { return usedLocal; }
    public int candidates() { return candidates; }

    public int rejectionCount() { return rejectionCount; }
    public double rejectionU(int i) { return rejected(i).u; }
    public double rejectionV(int i) { return rejected(i).v; }
    /** Rejection i's reason, formatted now (a new string). */
    public String rejectionReason(int i) { return rejected(i).why.format(); }

    /** Stage {@code s}'s time ({@link DetectionResult#STAGES}), nanoseconds. */
    public long stageNanos(int s) { return stageNanos[s]; }

    public long totalNanos() { long t = 0; for (long s : stageNanos) t += s; return t; }

    /** This frame's outcome as the immutable {@link DetectionResult} {@code detect(frame)} would have returned (allocates it). */
    public DetectionResult toResult() {
        List<MarkerObservation> ms = new ArrayList<>(markerCount);
        for (int i = 0; i < markerCount; i++) ms.add(observation(i));
        List<DetectionResult.Rejection> rs = new ArrayList<>(rejectionCount);
        for (int i = 0; i < rejectionCount; i++) rs.add(new DetectionResult.Rejection(rejectionU(i), rejectionV(i), rejectionReason(i)));
        return new DetectionResult(ms, ThresholdSelector.choice(threshold), usedLocal, candidates, rs, stageNanos);
    }

    private MarkerSlot marker(int i) {
        if (i < 0 || i >= markerCount) throw new IndexOutOfBoundsException("marker " + i + " of " + markerCount);
        return markers.get(i);
    }

    private Rejected rejected(int i) {
        if (i < 0 || i >= rejectionCount) throw new IndexOutOfBoundsException("rejection " + i + " of " + rejectionCount);
        return rejections.get(i);
    }

    // Filled by the detector: cleared, then its markers and rejections in order, then the frame's figures.

    void clear() { markerCount = 0; rejectionCount = 0; }

    void addMarker(MarkerSlot f) {
        if (markers.size() == markerCount) markers.add(new MarkerSlot());
        markers.get(markerCount++).copyOf(f);
    }

    void addRejection(double u, double v, Reason why) {
        if (rejections.size() == rejectionCount) rejections.add(new Rejected());
        Rejected r = rejections.get(rejectionCount++);
        r.u = u; r.v = v;
        r.why.copy(why);
    }

    void setFrame(int[] threshold, boolean usedLocal, int candidates, long[] stageNanos) {
        System.arraycopy(threshold, 0, this.threshold, 0, this.threshold.length);
        this.usedLocal = usedLocal;
        this.candidates = candidates;
        System.arraycopy(stageNanos, 0, this.stageNanos, 0, this.stageNanos.length);
    }
}

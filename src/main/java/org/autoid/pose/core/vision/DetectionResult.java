package org.autoid.pose.core.vision;

import java.util.List;

/**
 * What the detector found in one frame: markers ranked by quality (best first), how the frame
 * was thresholded, what was rejected and why, and the time each stage took.
 *
 * @param stageNanos gray+histogram, threshold, labelling, localization+reading (nanoseconds); the
 *                   record keeps its own copy and hands out copies, so a result never changes
 */
public record DetectionResult(List<MarkerObservation> markers, ThresholdSelector.Choice threshold, boolean usedLocal,
                              int candidates, List<Rejection> rejections, long[] stageNanos) {
    public static final String[] STAGES = {"gray", "threshold", "label", "localize"};

    /** A collection that looked like a marker but failed a check. */
    public record Rejection(double u, double v, String reason) {}

    public DetectionResult {
        markers = List.copyOf(markers);
        rejections = List.copyOf(rejections);
        stageNanos = stageNanos.clone();
    }

    @Override
    public long[] stageNanos() { return stageNanos.clone(); }

    public boolean found() { return !markers.isEmpty(); }

    public long totalNanos() { long t = 0; for (long s : stageNanos) t += s; return t; }
}

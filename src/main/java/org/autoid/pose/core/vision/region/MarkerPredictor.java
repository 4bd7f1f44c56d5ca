package org.autoid.pose.core.vision.region;

import org.autoid.pose.core.vision.DetectionResult;

import java.util.List;

/**
 * Tells the {@link RegionSearch} where to look first. Until a tracker predicts each track's
 * position (many-boxes issue), {@link LastDetections} says "where the markers were last frame";
 * a tracker implements this interface with its predictions.
 */
public interface MarkerPredictor {
    /** Expected markers in the next frame; empty when nothing is known (the whole frame is searched). */
    List<SearchHint> predict();

    /** What was found in the frame just searched (whole frame or regions). */
    void observe(DetectionResult result);
}

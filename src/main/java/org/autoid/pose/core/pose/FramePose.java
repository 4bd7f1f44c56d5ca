package org.autoid.pose.core.pose;

import org.autoid.pose.core.geometry.PoseEstimate;
import org.autoid.pose.core.vision.MarkerObservation;

/**
 * The pose found in one frame, or why there is none.
 *
 * @param marker   the chosen marker (null unless OK)
 * @param estimate its pose (null unless OK)
 * @param message  why this candidate was chosen, or why none was
 */
public record FramePose(FrameStatus status, String message, MarkerObservation marker, PoseEstimate estimate) {
    public static FramePose error(String message) { return new FramePose(FrameStatus.ERROR, message, null, null); }

    /** The quality figure reported: the detector's quality, lowered as the module fit worsens. */
    public double quality(double moduleTolerance) {
        if (marker == null || estimate == null) return 0;
        return marker.quality() * Math.max(0, 1 - estimate.moduleFit() / moduleTolerance);
    }
}

package org.autoid.pose.core.vision.region;

import org.autoid.pose.core.vision.DetectionResult;
import org.autoid.pose.core.vision.MarkerObservation;

import java.util.ArrayList;
import java.util.List;

/**
 * The simplest predictor: each marker of the last frame is expected where it was, within its own
 * half diagonal plus {@link #MARGIN_MODULES} modules of quiet zone and motion, plus {@link #MARGIN_PX}.
 */
public final class LastDetections implements MarkerPredictor {
    /** Quiet zone (1 module, marker.md) and about a module of motion between frames; more is found by the whole-frame search. */
    static final double MARGIN_MODULES = 2;
    static final double MARGIN_PX = 4;
    private final List<SearchHint> hints = new ArrayList<>();

    @Override
    public List<SearchHint> predict() { return hints; }

    @Override
    public void observe(DetectionResult result) {
        hints.clear();
        List<MarkerObservation> ms = result.markers();
        for (int j = 0, n = ms.size(); j < n; j++) {
            MarkerObservation m = ms.get(j);
            double half = 0;
            for (int i = 0; i < 4; i++) half = Math.max(half, Math.hypot(m.corner(2 * i) - m.u(), m.corner(2 * i + 1) - m.v()));
            hints.add(new SearchHint(m.u(), m.v(), half + MARGIN_MODULES * m.modulePx() + MARGIN_PX));
        }
    }
}

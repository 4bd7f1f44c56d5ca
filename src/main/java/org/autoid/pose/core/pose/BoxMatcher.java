package org.autoid.pose.core.pose;

import org.autoid.pose.core.geometry.BoxDimensions;
import org.autoid.pose.core.geometry.PoseEstimate;
import org.autoid.pose.core.geometry.PoseSolver;
import org.autoid.pose.core.vision.DetectionResult;
import org.autoid.pose.core.vision.MarkerObservation;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

/**
 * Several boxes in the reader's field, several markers in view: which marker is whose. A marker
 * belongs to a box when, carried onto the plane of the side it names at that box's height, its
 * module fits the box's PML module ({@link PoseSolver#fits}). A box gets a pose when exactly one
 * marker fits it and that marker fits no other box; when a marker fits two boxes (the same
 * module) or a box has two fitting markers, that box is {@code ambiguous} — never a guess.
 * With one box this is exactly {@link PoseFinder#find}. Pure: no threads, no IO.
 */
public final class BoxMatcher {
    private final PoseFinder finder;

    public BoxMatcher(PoseFinder finder) {
        this.finder = finder;
    }

    public PoseFinder finder() {
        return finder;
    }

    /** One answer per box, in the order given. */
    public List<FramePose> match(DetectionResult det, List<BoxDimensions> boxes) {
        if (boxes.size() == 1) return List.of(finder.find(det, boxes.get(0)));
        PoseSolver solver = finder.solver();
        List<MarkerObservation> markers = det.markers();
        boolean[][] fits = new boolean[boxes.size()][markers.size()];
        for (int b = 0; b < boxes.size(); b++)
            for (int m = 0; m < markers.size(); m++) {
                MarkerObservation o = markers.get(m);
                PoseEstimate e = solver.solve(o.side(), o.u(), o.v(), o.angleImgDeg(), o.corners(), boxes.get(b));
                fits[b][m] = e != null && solver.fits(e);
            }
        List<FramePose> out = new ArrayList<>(boxes.size());
        for (int b = 0; b < boxes.size(); b++) {
            List<Integer> mine = new ArrayList<>();
            for (int m = 0; m < markers.size(); m++) if (fits[b][m]) mine.add(m);
            if (mine.isEmpty()) {
                out.add(finder.find(det, boxes.get(b))); // the finder's own no-marker reason
                continue;
            }
            if (mine.size() > 1) {
                out.add(finder.find(det, boxes.get(b))); // the finder's own "n markers fit" ambiguity
                continue;
            }
            int m = mine.get(0);
            List<Integer> others = new ArrayList<>();
            for (int c = 0; c < boxes.size(); c++) if (c != b && fits[c][m]) others.add(c + 1);
            MarkerObservation o = markers.get(m);
            if (!others.isEmpty()) {
                out.add(new FramePose(FrameStatus.AMBIGUOUS, String.format(Locale.ROOT,
                        "the marker (side %d at %.0f,%.0f) also fits box %s in the field (same module %.2f mm): cannot tell whose it is",
                        o.side(), o.u(), o.v(), others, boxes.get(b).module() * 1000), null, null));
                continue;
            }
            DetectionResult only = new DetectionResult(List.of(o), det.threshold(), det.usedLocal(), det.candidates(),
                    det.rejections(), det.stageNanos());
            out.add(finder.find(only, boxes.get(b)));
        }
        return out;
    }
}

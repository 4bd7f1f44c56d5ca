package org.autoid.pose.core.pose;

import org.autoid.pose.core.geometry.BoxDimensions;
import org.autoid.pose.core.geometry.PoseEstimate;
import org.autoid.pose.core.geometry.PoseSolver;
import org.autoid.pose.core.vision.DetectionResult;
import org.autoid.pose.core.vision.MarkerDetector;
import org.autoid.pose.core.vision.MarkerObservation;
import org.autoid.pose.core.vision.image.RgbU8;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

/**
 * Chooses the box's up-side marker among the detector's candidates using what Auto-ID knows: the
 * box's dimensions and marker module from its PML. Exactly one candidate whose module fits makes a
 * pose; none gives {@code no-marker}; several give {@code ambiguous} — never a guess.
 */
public final class PoseFinder {
    private final PoseSolver solver;

    public PoseFinder(PoseSolver solver) { this.solver = solver; }

    public PoseSolver solver() { return solver; }

    /** A frame's pose and the detection it came from (the thorough one where that ran). */
    public record Search(FramePose pose, DetectionResult detection, boolean thorough) {}

    /**
     * The pose in a frame, detected here: the detector's first (cheap) search, and where that saw
     * markers but none of them is this box's up side, its thorough search
     * ({@link MarkerDetector#detectThoroughly}), which does not stop at the first marker read. In a
     * cluttered view the first marker read can be a second box's while this box's was merged with a
     * soft halo or not isolated at a coarse level (issue 12, q12). A frame whose box marker the first
     * search reads, and one where it found no marker at all (it then ran every fallback already), never
     * pay for the second.
     */
    public Search find(MarkerDetector detector, RgbU8 frame, BoxDimensions box) {
        DetectionResult d = detector.detect(frame);
        FramePose fp = find(d, box);
        if (fp.status() != FrameStatus.NO_MARKER || !d.found()) return new Search(fp, d, false);
        DetectionResult t = detector.detectThoroughly(frame);
        return new Search(find(t, box), t, true);
    }

    public FramePose find(DetectionResult det, BoxDimensions box) {
        if (det.markers().isEmpty()) {
            StringBuilder sb = new StringBuilder("no marker found");
            if (!det.rejections().isEmpty()) {
                sb.append(" (rejected: ");
                for (int i = 0; i < Math.min(3, det.rejections().size()); i++) {
                    var r = det.rejections().get(i);
                    if (i > 0) sb.append("; ");
                    sb.append(String.format(Locale.ROOT, "at %.0f,%.0f %s", r.u(), r.v(), r.reason()));
                }
                sb.append(')');
            }
            return new FramePose(FrameStatus.NO_MARKER, sb.toString(), null, null);
        }
        List<MarkerObservation> fitting = new ArrayList<>();
        List<PoseEstimate> estimates = new ArrayList<>();
        List<String> refused = new ArrayList<>();
        for (MarkerObservation m : det.markers()) {
            PoseEstimate e = solver.solve(m.side(), m.u(), m.v(), m.angleImgDeg(), m.corners(), box);
            if (e == null) { refused.add(String.format(Locale.ROOT, "side %d at %.0f,%.0f: ray misses its plane", m.side(), m.u(), m.v())); continue; }
            if (solver.fits(e)) { fitting.add(m); estimates.add(e); }
            else refused.add(String.format(Locale.ROOT, "side %d at %.0f,%.0f: module %.2f×%.2f mm, PML says %.2f mm",
                    m.side(), m.u(), m.v(), e.moduleLongM() * 1000, e.moduleShortM() * 1000, box.module() * 1000));
        }
        String others = refused.isEmpty() ? "" : "; refused " + String.join("; ", refused);
        if (fitting.isEmpty())
            return new FramePose(FrameStatus.NO_MARKER, det.markers().size() + " marker(s) seen, none is this box's up side" + others, null, null);
        if (fitting.size() > 1) {
            StringBuilder sb = new StringBuilder(fitting.size() + " markers fit the box's module:");
            for (MarkerObservation m : fitting) sb.append(String.format(Locale.ROOT, " side %d at %.0f,%.0f;", m.side(), m.u(), m.v()));
            return new FramePose(FrameStatus.AMBIGUOUS, sb.append(" cannot tell which is the box").toString(), null, null);
        }
        MarkerObservation m = fitting.get(0);
        PoseEstimate e = estimates.get(0);
        String why = String.format(Locale.ROOT, "side %d: module %.2f×%.2f mm fits PML %.2f mm (%.1f%%)%s",
                m.side(), e.moduleLongM() * 1000, e.moduleShortM() * 1000, box.module() * 1000, e.moduleFit() * 100, others);
        return new FramePose(FrameStatus.OK, why, m, e);
    }
}

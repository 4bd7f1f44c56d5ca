package org.autoid.pose.core.calib;

import org.autoid.pose.core.vision.Homography;
import org.autoid.pose.core.vision.MarkerObservation;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;

/**
 * Which detected marker is which marker of the calibration sheet. Codes repeat on the sheet, so a
 * code alone does not identify a marker; the layout does:
 * <ol>
 *   <li>Hypotheses: each detection d and each sheet marker j with d's code. d's four corners give the
 *       homography marker frame → image, hence sheet → image under the hypothesis "d is j"; it
 *       predicts where every sheet marker appears. The hypothesis is scored by how many other
 *       detections lie within 2 modules of a predicted sheet marker with their own code.</li>
 *   <li>Growth from the best hypothesis: an unassigned detection is predicted from its nearest
 *       assigned neighbour's homography (short extrapolation, so lens distortion hardly matters) and
 *       takes the same-code sheet marker predicted within 1.5 modules of it.</li>
 *   <li>A sheet marker claimed by two detections is dropped (both).</li>
 * </ol>
 * Same-code markers are at least 90 mm (15 modules) apart on the sheet, far beyond these tolerances.
 */
public final class SheetMatcher {
    private SheetMatcher() {}

    public record Match(CalibrationSheet.Placed marker, MarkerObservation seen) {}

    private static final double[] MARKER_CORNERS = {-3.5, -1.5, 3.5, -1.5, 3.5, 1.5, -3.5, 1.5};

    public static List<Match> match(CalibrationSheet sheet, List<MarkerObservation> seen) {
        List<CalibrationSheet.Placed> placed = sheet.markers();
        int n = seen.size();
        if (n == 0) return List.of();
        Homography[] hs = new Homography[n];
        for (int i = 0; i < n; i++) hs[i] = Homography.fit(MARKER_CORNERS, seen.get(i).corners());
        double u = sheet.module();
        int bestD = -1, bestCount = -1;
        CalibrationSheet.Placed bestJ = null;
        double bestDist = Double.MAX_VALUE;
        for (int d = 0; d < n; d++) {
            if (hs[d] == null) continue;
            for (CalibrationSheet.Placed j : placed) {
                if (j.side() != seen.get(d).side()) continue;
                int count = 0;
                double dist = 0;
                for (int e = 0; e < n; e++) {
                    if (e == d) continue;
                    double best = nearest(hs[d], j, seen.get(e), placed, u, null);
                    if (best < 2.0 * seen.get(e).modulePx()) { count++; dist += best; }
                }
                if (count > bestCount || (count == bestCount && dist < bestDist)) { bestCount = count; bestDist = dist; bestD = d; bestJ = j; }
            }
        }
        if (bestD < 0) return List.of();
        CalibrationSheet.Placed[] assigned = new CalibrationSheet.Placed[n];
        assigned[bestD] = bestJ;
        boolean changed = true;
        while (changed) {
            changed = false;
            for (int e = 0; e < n; e++) {
                if (assigned[e] != null) continue;
                int a = -1;
                double ad = Double.MAX_VALUE;
                for (int i = 0; i < n; i++) {
                    if (assigned[i] == null || hs[i] == null) continue;
                    double dd = Math.hypot(seen.get(i).u() - seen.get(e).u(), seen.get(i).v() - seen.get(e).v());
                    if (dd < ad) { ad = dd; a = i; }
                }
                if (a < 0) break;
                CalibrationSheet.Placed[] which = new CalibrationSheet.Placed[1];
                double best = nearest(hs[a], assigned[a], seen.get(e), placed, u, which);
                if (best < 1.5 * seen.get(e).modulePx()) { assigned[e] = which[0]; changed = true; }
            }
        }
        Map<Integer, Integer> claims = new HashMap<>();
        for (CalibrationSheet.Placed p : assigned) if (p != null) claims.merge(p.index(), 1, Integer::sum);
        List<Match> out = new ArrayList<>();
        for (int e = 0; e < n; e++)
            if (assigned[e] != null && claims.get(assigned[e].index()) == 1) out.add(new Match(assigned[e], seen.get(e)));
        return out;
    }

    /** Image distance from detection e to the nearest same-code sheet marker predicted by h (the homography of a detection taken as sheet marker j). */
    private static double nearest(Homography h, CalibrationSheet.Placed j, MarkerObservation e, List<CalibrationSheet.Placed> placed,
                                  double u, CalibrationSheet.Placed[] which) {
        double best = Double.MAX_VALUE;
        double[] q = new double[2];
        for (CalibrationSheet.Placed k : placed) {
            if (k.side() != e.side()) continue;
            h.map((k.x() - j.x()) / u, (k.y() - j.y()) / u, q);
            double dd = Math.hypot(q[0] - e.u(), q[1] - e.v());
            if (dd < best) { best = dd; if (which != null) which[0] = k; }
        }
        return best;
    }
}

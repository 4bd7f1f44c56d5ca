package org.autoid.pose.core.vision;

import org.autoid.pose.core.vision.image.GrayU8;

/**
 * The marker's outer rectangle from three of its edges (issue 12). A highlight beside the marker
 * lifts the quiet zone along one edge, or joins the light frame there; the edge fit then puts that
 * edge in the halo (the rectangle too long or too wide: "refined aspect not 7:3", the cells read
 * a module off: "cell i not uniform", "frame band broken at the end"), though the other three
 * edges are clean. Where the first reading failed with glare in view, each edge in turn is put
 * where the marker's 7:3 shape puts it from the opposite edge and the two beside it, and the cells
 * are read again through that rectangle; the first rectangle that reads with every cell clearly
 * (margin ≥ {@link #MIN_MARGIN}), its rebuilt edge as long as the opposite one (within
 * {@link #PARALLEL}), is kept. The reading runs
 * every guard of the first one (the light ceiling, the glare refusals), and the caller adds the new
 * paths' checks (quiet zone clear on two sides, solid frame band), so a rectangle guessed wrong
 * costs a failed reading, not a wrong side.
 *
 * <p>Perspective changes the 7:3 ratio by a few per cent at the rig's tilt; the rebuilt edge is
 * placed from the kept edge's own length, so it is off by that much of the marker, under a quarter
 * module, which the cell reader's ±¼-module samples tolerate.
 */
final class ThreeEdges {
    /** A rectangle rebuilt from three edges, and the cells read through it: this object's own, valid until its next {@link #read} (issue 16). */
    static final class Completed {
        private double[] corners;
        private SideReader.Reading reading;
        private int rebuiltEdge;

        double[] corners() { return corners; }
        SideReader.Reading reading() { return reading; }
        int rebuiltEdge() { return rebuiltEdge; }
    }
    private final Completed completed = new Completed();

    private final double[] k2 = new double[8];
    // Each guess's homography and reading are this object's own (issue 16); a Completed is made only for the one that reads.
    private final Homography homography = new Homography();
    private final double[] homographyWork = new double[Homography.WORK];
    private final SideReader.Reading reading = new SideReader.Reading();
    /** Least cell margin (SideReader's worst |mean|, 0–1) of a reading through a guessed rectangle. */
    static final double MIN_MARGIN = 0.4;
    /** How much the rebuilt edge's length may differ from its opposite's: perspective at the rigs' tilts changes it by a few per cent. */
    static final double PARALLEL = 0.1;

    /**
     * Tries the four rebuilt rectangles of corners {@code k} (MarkerCorners order); null when none
     * reads. Edge 0 is y = −1.5, 1 is x = +3.5, 2 is y = +1.5, 3 is x = −3.5.
     */
    Completed read(GrayU8 g, double[] k, SideReader reader, double minContrast, boolean light, double lightLevel, double darkLevel,
                   double aspectTol) {
        for (int e = 0; e < 4; e++) {
            rebuilt(k, e, k2);
            // Nothing to gain where the edge was already where the shape puts it (within a tenth of a module).
            double module = MarkerCorners.modulePx(k);
            if (moved(k, k2) < 0.1 * module) continue;
            if (Math.abs(MarkerCorners.aspect(k2) / (7.0 / 3.0) - 1) > aspectTol) continue;
            // The edges beside the rebuilt one must be near parallel: the rebuilt edge as long as its
            // opposite within PARALLEL. A halo that bent them (fitted over their whole length) makes
            // the kept edge's length, and so the 7:3 guess, wrong (seed 7: one wrong side, 0.79).
            double rebuiltLen = e % 2 == 0 ? MarkerCorners.dist(k2, 0, 1) : MarkerCorners.dist(k2, 1, 2);
            double oppositeLen = e % 2 == 0 ? MarkerCorners.dist(k2, 3, 2) : MarkerCorners.dist(k2, 0, 3);
            if (e == 2 || e == 3) { double t = rebuiltLen; rebuiltLen = oppositeLen; oppositeLen = t; }
            if (Math.abs(rebuiltLen / oppositeLen - 1) > PARALLEL) continue;
            if (!homography.refit(MarkerCorners.OUTER, k2, homographyWork)) continue;
            SideReader.Reading r = reader.read(g, homography, minContrast, light, lightLevel, darkLevel, reading);
            // Four guesses are four chances to misread a marginal cell (a shadow edge across it): a
            // guessed rectangle must read every cell clearly (measured: real-light readings ≥ 0.48,
            // the one wrong side of gradient-shadow at 640×480 read at 0.24).
            if (r != null && r.margin() >= MIN_MARGIN) {
                completed.corners = k2; completed.reading = r; completed.rebuiltEdge = e;
                return completed;
            }
        }
        return null;
    }

    private static double moved(double[] a, double[] b) {
        double m = 0;
        for (int i = 0; i < 4; i++) m = Math.max(m, Math.hypot(a[2 * i] - b[2 * i], a[2 * i + 1] - b[2 * i + 1]));
        return m;
    }

    /**
     * Corners {@code k} with edge e moved along the two edges beside it to where 7:3 of the
     * opposite edge's length puts it (a long edge 3/7 of its opposite's length from it, a short
     * edge 7/3).
     */
    static double[] rebuilt(double[] k, int e, double[] out) {
        System.arraycopy(k, 0, out, 0, 8);
        // The moved corners (a, b) and the kept corners they run from along the edges beside (fa, fb).
        int a, b, fa, fb;
        double ratio;
        switch (e) {
            case 0 -> { a = 0; b = 1; fa = 3; fb = 2; ratio = 3.0 / 7.0; }
            case 2 -> { a = 3; b = 2; fa = 0; fb = 1; ratio = 3.0 / 7.0; }
            case 1 -> { a = 1; b = 2; fa = 0; fb = 3; ratio = 7.0 / 3.0; }
            default -> { a = 0; b = 3; fa = 1; fb = 2; ratio = 7.0 / 3.0; }
        }
        double d = ratio * MarkerCorners.dist(k, fa, fb);
        place(k, fa, a, d, out);
        place(k, fb, b, d, out);
        return out;
    }

    /** Corner {@code to} put at distance d from corner {@code from}, on the line from {@code from} through the old {@code to}. */
    private static void place(double[] k, int from, int to, double d, double[] out) {
        double dx = k[2 * to] - k[2 * from], dy = k[2 * to + 1] - k[2 * from + 1], n = Math.hypot(dx, dy);
        out[2 * to] = k[2 * from] + d * dx / n;
        out[2 * to + 1] = k[2 * from + 1] + d * dy / n;
    }
}

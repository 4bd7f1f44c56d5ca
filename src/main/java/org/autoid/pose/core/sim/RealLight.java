package org.autoid.pose.core.sim;

import org.autoid.pose.core.geometry.BoxDimensions;
import org.autoid.pose.core.geometry.CameraParams;
import org.autoid.pose.core.geometry.ExactCamera;
import org.autoid.pose.core.geometry.Pose;
import org.autoid.pose.core.geometry.Side;
import org.autoid.pose.core.vision.Homography;

import java.util.SplittableRandom;

/**
 * Places the conditions of real light and real tables relative to a scene's up marker (issue 12):
 * a specular highlight beside the marker or over its cells, a hand that covers part of the box but
 * not the marker, a second box with another module. Positions are chosen in marker coordinates
 * (modules, marker.md) and mapped to the image through the homography of the true corners.
 */
public final class RealLight {
    private RealLight() {}

    /** Where a highlight beside the marker lies: beyond one end, beyond a long edge, or off a corner. */
    public enum Beside { END, LONG_EDGE, CORNER }

    /** Most light a highlight "beside" the marker may add anywhere on the cell window: a tenth of the print's contrast. */
    static final double MAX_ON_CELLS = 0.1;
    /** Least light it adds where it is nearest the outer rectangle: half the contrast, so a threshold joins it to the marker. */
    static final double MIN_AT_EDGE = 0.5;

    /**
     * A highlight beside the marker (quiet zone, touching the light frame or one end of the bar,
     * never covering the cells): σ 0.6–2 modules (ellipse 0.4–1), peak 120–450 grey levels added
     * (the print is 42–230: most saturate), centred beyond the outer edge. Drawn again until it adds
     * at most {@link #MAX_ON_CELLS} of the contrast on the cell window and at least {@link #MIN_AT_EDGE} at the edge.
     */
    public static SceneSpec.Highlight besideMarker(SceneSpec spec, Beside where, SplittableRandom rng) {
        GroundTruth gt = SceneRenderer.groundTruth(spec);
        Homography h = toImage(gt);
        double u = gt.modulePx(), contrast = Math.abs(spec.colours().markerLight() - spec.colours().markerDark());
        for (int tries = 0; tries < 2000; tries++) {
            double sx = rng.nextBoolean() ? 1 : -1, sy = rng.nextBoolean() ? 1 : -1;
            double mx, my, ex, ey; // centre, and the outer-rectangle point nearest it (modules)
            switch (where) {
                case END -> { double d = rng.nextDouble(0, 2); mx = sx * (3.5 + d); my = rng.nextDouble(-1.5, 1.5); ex = sx * 3.5; ey = my; }
                case LONG_EDGE -> { double d = rng.nextDouble(0, 1.5); mx = rng.nextDouble(-3.5, 3.5); my = sy * (1.5 + d); ex = mx; ey = sy * 1.5; }
                default -> { mx = sx * (3.5 + rng.nextDouble(0, 1.5)); my = sy * (1.5 + rng.nextDouble(0, 1.5)); ex = sx * 3.5; ey = sy * 1.5; }
            }
            double sigma = rng.nextDouble(0.6, 2.0) * u;
            double[] c = map(h, mx, my);
            SceneSpec.Highlight hl = new SceneSpec.Highlight(c[0], c[1], sigma, sigma * rng.nextDouble(0.4, 1), rng.nextDouble(0, 180), rng.nextDouble(120, 450));
            double[] e = map(h, ex, ey);
            if (hl.at(e[0], e[1]) < MIN_AT_EDGE * contrast) continue;
            if (maxOverWindow(hl, h) > MAX_ON_CELLS * contrast) continue;
            return hl;
        }
        throw new IllegalStateException("no highlight beside the marker fits (" + where + ", module " + u + " px)");
    }

    /** A highlight over the cell window: centre on it, σ 0.4–1.5 modules, peak 60–450 grey levels. */
    public static SceneSpec.Highlight overCells(SceneSpec spec, SplittableRandom rng) {
        GroundTruth gt = SceneRenderer.groundTruth(spec);
        Homography h = toImage(gt);
        double u = gt.modulePx();
        double[] c = map(h, rng.nextDouble(-2.5, 2.5), rng.nextDouble(-0.5, 0.5));
        double sigma = rng.nextDouble(0.4, 1.5) * u;
        return new SceneSpec.Highlight(c[0], c[1], sigma, sigma * rng.nextDouble(0.5, 1), rng.nextDouble(0, 180), rng.nextDouble(60, 450));
    }

    /** A highlight anywhere in the image (for empty tables): σ 0.6–6 modules of the suite's box, peak 100–450. */
    public static SceneSpec.Highlight anywhere(CameraParams cam, double modulePx, SplittableRandom rng) {
        double sigma = rng.nextDouble(0.6, 6) * modulePx;
        return new SceneSpec.Highlight(rng.nextDouble(0, cam.width()), rng.nextDouble(0, cam.height()), sigma,
                sigma * rng.nextDouble(0.3, 1), rng.nextDouble(0, 180), rng.nextDouble(100, 450));
    }

    /**
     * A hand over part of the box, off the marker and its quiet zone: palm 1.2–2 marker lengths wide,
     * pointing anywhere, moved out from the marker along a random direction until it clears
     * the quiet zone, then up to half a palm further.
     */
    public static SceneSpec.Hand handOffMarker(SceneSpec spec, SplittableRandom rng) {
        GroundTruth gt = SceneRenderer.groundTruth(spec);
        Homography h = toImage(gt);
        double palm = rng.nextDouble(1.2, 2.0) * 7 * gt.modulePx();
        double ang = rng.nextDouble(0, 360), dir = rng.nextDouble(0, 2 * Math.PI);
        double cu = gt.centreU(), cv = gt.centreV();
        int rgb = SKIN[rng.nextInt(SKIN.length)];
        for (double r = 0; r < 20 * palm; r += 0.1 * palm) {
            SceneSpec.Hand hand = new SceneSpec.Hand(cu + r * Math.cos(dir), cv + r * Math.sin(dir), ang, palm, rgb);
            if (clearOfQuietZone(hand, h)) {
                double extra = rng.nextDouble(0, 0.5) * palm;
                return new SceneSpec.Hand(hand.u() + extra * Math.cos(dir), hand.v() + extra * Math.sin(dir), ang, palm, rgb);
            }
        }
        throw new IllegalStateException("no place for the hand off the marker");
    }

    private static final int[] SKIN = {0xE0B89A, 0xC8A088, 0x9A6B4F, 0x6B4634};

    /**
     * A second box, 0.14 × 0.07 × 0.07 m with a 7 mm module (1.4× the suites'), resting with a random
     * side up and yaw where its up marker is in view, its footprint clear of the first box's and
     * its image clear of the first marker's quiet zone; {@link SceneSpec.SecondBox#NONE} if no place is found.
     */
    public static SceneSpec.SecondBox secondBox(SceneSpec spec, SplittableRandom rng) {
        BoxDimensions other = new BoxDimensions(0.14, 0.07, 0.07, 0.007);
        ExactCamera cam = new ExactCamera(spec.camera());
        Pose main = spec.pose();
        double clear = halfDiagonal(spec.box()) + halfDiagonal(other) + 0.01;
        for (int tries = 0; tries < 200; tries++) {
            Side side = Side.of(rng.nextInt(1, 7));
            double yaw = rng.nextDouble(0, 360);
            double[] xy;
            try { xy = SceneSuites.placeMarkerInFrame(spec.camera(), other, side, yaw, rng); }
            catch (IllegalStateException e) { continue; }
            if (Math.hypot(xy[0] - main.centre().x(), xy[1] - main.centre().y()) < clear) continue;
            Pose p = Pose.resting(other, side, xy[0], xy[1], yaw);
            if (!SceneSuites.fits(cam, other, p, 2)) continue;
            return new SceneSpec.SecondBox(other, p);
        }
        return SceneSpec.SecondBox.NONE;
    }

    private static double halfDiagonal(BoxDimensions b) {
        return 0.5 * Math.sqrt(b.length() * b.length() + b.width() * b.width() + b.height() * b.height());
    }

    private static boolean clearOfQuietZone(SceneSpec.Hand hand, Homography h) {
        for (double x = -4.5; x <= 4.5 + 1e-9; x += 0.5)
            for (double y = -2.5; y <= 2.5 + 1e-9; y += 0.5) {
                double[] p = map(h, x, y);
                if (Effects.handCovers(hand, p[0], p[1])) return false;
            }
        return true;
    }

    /** The most light the highlight adds on the cell window (|x| ≤ 2.5, |y| ≤ 0.5 modules). */
    static double maxOverWindow(SceneSpec.Highlight hl, Homography h) {
        double most = 0;
        for (double x = -2.5; x <= 2.5 + 1e-9; x += 0.25)
            for (double y = -0.5; y <= 0.5 + 1e-9; y += 0.25) {
                double[] p = map(h, x, y);
                most = Math.max(most, hl.at(p[0], p[1]));
            }
        return most;
    }

    /** Marker coordinates (modules) → image, through the true outer corners. */
    static Homography toImage(GroundTruth gt) {
        double[] k = new double[8];
        for (int i = 0; i < 4; i++) { k[2 * i] = gt.corners().get(i).u(); k[2 * i + 1] = gt.corners().get(i).v(); }
        return Homography.fit(new double[] {-3.5, -1.5, 3.5, -1.5, 3.5, 1.5, -3.5, 1.5}, k);
    }

    private static double[] map(Homography h, double x, double y) {
        double[] out = new double[2];
        h.map(x, y, out);
        return out;
    }
}

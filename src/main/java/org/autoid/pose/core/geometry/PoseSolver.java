package org.autoid.pose.core.geometry;

/**
 * Marker in the image + box dimensions + camera → the box's pose (geometry.md, "The pose").
 * The face carrying the marker lies in the plane {@code z = e} (e = the box's vertical extent
 * with that side up). Exact model: the four refined corners and the centre are carried onto that
 * plane along their rays; the yaw is the world direction of the marker's axis. Paper model
 * (§5.1.5): the centre through the paper's linear footprint map, the yaw the image angle.
 *
 * <p>Auto-ID checks vision here: carried onto its plane, a marker must have the module the PML
 * implies (marker.md). A foreshortened marker on a vertical face, carried onto the plane of the
 * side it names, comes out the wrong size and is refused.
 */
public final class PoseSolver {
    /**
     * The relative module error accepted with the exact model unless configured otherwise (docs/pose.md, "Choosing the
     * up side"): the one value the batch, the station and the window share. 8 %, not the 12 % it was: out of sample
     * (seeds 13 and 31, the glare suites) a halo pulling one edge of the marker's rectangle out by ¾–1 module let the
     * cells, read through the shifted rectangle, give another side, every time with the module 9.3–12 % off; genuine
     * readings stay within 8 % in 10 441 of 10 447 (docs/accuracy.md, "Wrong sides out of sample").
     */
    public static final double DEFAULT_MODULE_TOLERANCE = 0.08;
    /**
     * The paper's model (§5.1.5) measures the module through its linear footprint map, off by more than 8 % on a
     * tilted table (`strong-tilt` would read 39 % instead of 67 %): it keeps the 12 % it always had.
     */
    public static final double PAPER_MODULE_TOLERANCE = 0.12;

    /** The default tolerance for {@code camera}: {@link #PAPER_MODULE_TOLERANCE} for the paper's model, else {@link #DEFAULT_MODULE_TOLERANCE}. */
    public static double defaultModuleTolerance(CameraModel camera) {
        return camera instanceof PaperCamera ? PAPER_MODULE_TOLERANCE : DEFAULT_MODULE_TOLERANCE;
    }

    private final CameraModel camera;
    private final boolean paper;
    private final double moduleTolerance;

    /** @param moduleTolerance accepted relative module error, e.g. {@link #DEFAULT_MODULE_TOLERANCE} */
    public PoseSolver(CameraModel camera, double moduleTolerance) {
        this.camera = camera;
        this.paper = camera instanceof PaperCamera;
        this.moduleTolerance = moduleTolerance;
    }

    public double moduleTolerance() { return moduleTolerance; }

    /**
     * @param side        side number read from the marker
     * @param u           image centre of the marker
     * @param v           image centre of the marker
     * @param angleImgDeg marker axis in the image, counter-clockwise on screen
     * @param corners     outer corners in reading order (marker.md points (-3.5,-1.5), (3.5,-1.5), (3.5,1.5), (-3.5,1.5))
     * @return the estimate, or null when a ray misses the plane
     */
    public PoseEstimate solve(int side, double u, double v, double angleImgDeg, double[] corners, BoxDimensions box) {
        Side s = Side.of(side);
        double e = s.verticalExtent(box);
        Vec3 c = camera.pixelToPlane(u, v, e);
        Vec3[] w = new Vec3[4];
        for (int i = 0; i < 4; i++) {
            w[i] = camera.pixelToPlane(corners[2 * i], corners[2 * i + 1], e);
            if (w[i] == null) return null;
        }
        if (c == null) return null;
        double longM = (w[1].minus(w[0]).norm() + w[2].minus(w[3]).norm()) / 14;
        double shortM = (w[3].minus(w[0]).norm() + w[2].minus(w[1]).norm()) / 6;
        double fit = Math.max(Math.abs(longM / box.module() - 1), Math.abs(shortM / box.module() - 1));
        double yaw;
        if (paper) yaw = angleImgDeg; // the paper: "the angle of the box is assumed to be the angle of the pattern"
        else {
            Vec3 axis = w[1].minus(w[0]).plus(w[2].minus(w[3]));
            yaw = Math.toDegrees(Math.atan2(axis.y(), axis.x()));
        }
        return new PoseEstimate(Pose.resting(box, s, c.x(), c.y(), yaw), longM, shortM, fit);
    }

    /** Whether an estimate's module agrees with the box's PML module. */
    public boolean fits(PoseEstimate est) { return est.moduleFit() <= moduleTolerance; }
}

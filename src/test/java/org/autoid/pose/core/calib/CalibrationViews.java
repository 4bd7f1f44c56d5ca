package org.autoid.pose.core.calib;

import org.autoid.pose.core.geometry.CameraParams;
import org.autoid.pose.core.print.PageSize;
import org.autoid.pose.core.sim.SheetRenderer;
import org.autoid.pose.core.vision.MarkerDetector;

import java.util.ArrayList;
import java.util.List;

/** Renders views of the calibration sheet lying on the table through a known camera, for the calibration tests. */
public final class CalibrationViews {
    private CalibrationViews() {}

    public static final CalibrationSheet SHEET = CalibrationSheet.of(PageSize.LETTER);

    /** Sheet poses (x m, y m, yaw deg) as fractions of the camera's footprint half-size: spread over the image. */
    public static final double[][] SPREAD = java.util.stream.IntStream.range(0, 6).mapToObj(SimulatedSheet::spread).toArray(double[][]::new);

    public static SheetRenderer.Spec spec(CameraParams cam, double x, double y, double yawDeg, double z, long seed) {
        return SimulatedSheet.spec(SHEET, cam, new SimulatedSheet.Placement(x, y, yawDeg, z), false, seed);
    }

    /** Where the image centre's ray meets the table, and the footprint's half-sizes there (approximately). */
    public static double[] footprint(CameraParams cam) { return SimulatedSheet.footprint(cam); }

    /** Renders, detects and identifies the sheet in {@code n} spread views. */
    static List<CameraCalibrator.View> views(CameraParams cam, int n, long seed) { return views(cam, n, seed, new double[n]); }

    /** As {@link #views(CameraParams, int, long)} with view i's sheet raised to z[i] (on a block of known height). */
    static List<CameraCalibrator.View> views(CameraParams cam, int n, long seed, double[] z) {
        double[] fp = footprint(cam);
        List<CameraCalibrator.View> out = new ArrayList<>();
        MarkerDetector det = new MarkerDetector();
        for (int i = 0; i < n; i++) {
            double[] s = SPREAD[i % SPREAD.length];
            double shrink = (cam.heightM() - z[i]) / cam.heightM(); // the footprint is smaller on a raised plane
            SheetRenderer.Result r = SheetRenderer.render(spec(cam, fp[0] + s[0] * fp[2] * shrink, fp[1] + s[1] * fp[3] * shrink, s[2], z[i], seed + i));
            out.add(SheetView.detect(det, SHEET, r.image(), z[i]).toView("view" + i));
        }
        return out;
    }
}

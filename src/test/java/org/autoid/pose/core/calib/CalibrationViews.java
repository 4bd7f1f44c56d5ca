package org.autoid.pose.core.calib;

import org.autoid.pose.core.geometry.CameraParams;
import org.autoid.pose.core.print.PageSize;
import org.autoid.pose.core.sim.SheetRenderer;
import org.autoid.pose.core.vision.MarkerDetector;
import org.autoid.pose.core.vision.MarkerObservation;

import java.util.ArrayList;
import java.util.List;

/** Renders views of the calibration sheet lying on the table through a known camera, for the calibration tests. */
public final class CalibrationViews {
    private CalibrationViews() {}

    public static final CalibrationSheet SHEET = CalibrationSheet.of(PageSize.LETTER);

    /** Sheet poses (x m, y m, yaw deg) as fractions of the camera's footprint half-size: spread over the image. */
    public static final double[][] SPREAD = {{0, 0, 90}, {-0.45, 0.45, 3}, {0.45, 0.45, 177}, {0.45, -0.45, 92}, {-0.45, -0.45, 268}, {0.0, 0.5, 45}};

    public static SheetRenderer.Spec spec(CameraParams cam, double x, double y, double yawDeg, double z, long seed) {
        List<SheetRenderer.SheetMarker> ms = new ArrayList<>();
        for (CalibrationSheet.Placed p : SHEET.markers()) ms.add(new SheetRenderer.SheetMarker(p.side(), p.x(), p.y()));
        double gh = CalibrationSheet.gridSize()[1] * 1000;
        double offY = (PageSize.LETTER.heightMm / 2 - (PageSize.MARGIN_MM + gh / 2)) / 1000; // page centre below the grid centre
        return new SheetRenderer.Spec(cam, ms, CalibrationSheet.MODULE_M, PageSize.LETTER.widthMm / 1000, PageSize.LETTER.heightMm / 1000,
                0, -offY, x, y, yawDeg, z, false, 4, 1.0, 0.4, seed);
    }

    /** Where the image centre's ray meets the table, and the footprint's half-sizes there (approximately). */
    public static double[] footprint(CameraParams cam) {
        var ex = new org.autoid.pose.core.geometry.ExactCamera(cam);
        var c = ex.pixelToPlane(cam.width() / 2.0, cam.height() / 2.0, 0);
        double hx = cam.heightM() * Math.tan(Math.toRadians(cam.fovXDeg() / 2)), hy = cam.heightM() * Math.tan(Math.toRadians(cam.fovYDeg() / 2));
        return new double[] {c.x(), c.y(), hx, hy};
    }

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
            List<MarkerObservation> seen = det.detect(r.image()).markers();
            List<CameraCalibrator.Corners> cs = new ArrayList<>();
            for (SheetMatcher.Match m : SheetMatcher.match(SHEET, seen)) cs.add(new CameraCalibrator.Corners(m.marker(), m.seen().corners()));
            out.add(new CameraCalibrator.View("view" + i, cs, z[i]));
        }
        return out;
    }
}

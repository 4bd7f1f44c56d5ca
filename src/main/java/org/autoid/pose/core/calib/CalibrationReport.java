package org.autoid.pose.core.calib;

import org.autoid.pose.core.geometry.CameraParams;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Map;

/** The calibration report as lines of text (docs/calibration.md §5), shared by the CLI and the window. */
public final class CalibrationReport {
    private CalibrationReport() {}

    /** RMS and worst corner, each parameter with its standard uncertainty ("(fixed)" when kept), then each view's sheet pose and RMS. */
    public static List<String> lines(CameraCalibrator.Result r) {
        CameraParams c = r.camera();
        Map<String, Double> s = r.sigma();
        List<String> out = new ArrayList<>();
        out.add(f("reprojection RMS %.3f px, worst corner %.3f px, %d markers (%d corners), %d iterations",
                r.rmsPx(), r.maxErrorPx(), r.markers(), 4 * r.markers(), r.iterations()));
        out.add(f("height_m    %.5f  ± %s", c.heightM(), sig(s, "height_m", "%.5f")));
        out.add(f("tilt_x_deg  %.4f  ± %s", c.tiltXDeg(), sig(s, "tilt_x_deg", "%.4f")));
        out.add(f("tilt_y_deg  %.4f  ± %s", c.tiltYDeg(), sig(s, "tilt_y_deg", "%.4f")));
        out.add(f("fov_x_deg   %.4f  ± %s  (fov_y_deg %.4f: square pixels)", c.fovXDeg(), sig(s, "fov_x_deg", "%.4f"), c.fovYDeg()));
        out.add(f("lens_k      %.5f  ± %s", c.lensK(), sig(s, "lens_k", "%.5f")));
        out.add(f("cx, cy      %.2f, %.2f  ± %s, %s", c.cx(), c.cy(), sig(s, "cx", "%.2f"), sig(s, "cy", "%.2f")));
        for (int i = 0; i < r.sheetPoses().size(); i++) {
            double[] p = r.sheetPoses().get(i);
            out.add(f("view %d: sheet at x %.4f m, y %.4f m, yaw %.2f°, RMS %.3f px", i + 1, p[0], p[1], p[2], r.viewRmsPx().get(i)));
        }
        return out;
    }

    private static String f(String fmt, Object... args) { return String.format(Locale.ROOT, fmt, args); }

    private static String sig(Map<String, Double> s, String k, String fmt) {
        Double v = s.get(k);
        return v == null ? "(fixed)" : String.format(Locale.ROOT, fmt, v);
    }
}

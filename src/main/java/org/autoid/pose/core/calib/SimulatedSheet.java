package org.autoid.pose.core.calib;

import org.autoid.pose.core.geometry.CameraParams;
import org.autoid.pose.core.geometry.ExactCamera;
import org.autoid.pose.core.geometry.Vec3;
import org.autoid.pose.core.print.PageSize;
import org.autoid.pose.core.sim.SheetRenderer;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

/**
 * Calibration-sheet views rendered through a known camera, for calibrating without hardware (the
 * window's "simulated sheet" and the tests): the printed page as {@link CalibrationSheet} lays it
 * out, lying on the table or on a block, through {@link SheetRenderer} with mild realism
 * (4 × 4 supersampled edges, blur σ 0.4 px, noise σ 1).
 *
 * <p>{@link #plan} spreads the sheet over the image — centre, the four corners, the top edge — at
 * different yaws (the corners fix the lens k), and puts two of the views on a
 * {@value #BLOCK_M} m block: with a camera tilted only a few degrees that is what tells the height
 * from the field of view (docs/calibration.md §3).
 */
public final class SimulatedSheet {
    private SimulatedSheet() {}

    /** Height of the block under the raised views (metres). */
    public static final double BLOCK_M = 0.05;

    /** Sheet poses as fractions of the camera's footprint half-size (x, y) and yaw (deg), and whether on the block. */
    private static final double[][] SPREAD = {{0, 0, 90, 0}, {-0.45, 0.45, 3, 0}, {0.45, 0.45, 177, 1}, {0.45, -0.45, 92, 0}, {-0.45, -0.45, 268, 1}, {0.0, 0.5, 45, 0}};

    /** Where the sheet lies: centre (world, metres), yaw (deg), height of its plane (metres). */
    public record Placement(double x, double y, double yawDeg, double z) {
        public String describe() {
            return String.format(Locale.ROOT, "sheet at (%.0f, %.0f) mm, yaw %.0f°%s", x * 1000, y * 1000, yawDeg,
                    z > 0 ? String.format(Locale.ROOT, ", on a %.0f mm block", z * 1000) : ", on the table");
        }
    }

    /** Where the image centre's ray meets the table, and the footprint's half-sizes there (approximately): (x, y, hx, hy). */
    public static double[] footprint(CameraParams cam) {
        Vec3 c = new ExactCamera(cam).pixelToPlane(cam.width() / 2.0, cam.height() / 2.0, 0);
        double hx = cam.heightM() * Math.tan(Math.toRadians(cam.fovXDeg() / 2)), hy = cam.heightM() * Math.tan(Math.toRadians(cam.fovYDeg() / 2));
        return new double[] {c.x(), c.y(), hx, hy};
    }

    /** Fraction-of-footprint poses (x, y, yaw deg), as in {@link #plan}. */
    public static double[] spread(int i) {
        double[] s = SPREAD[Math.floorMod(i, SPREAD.length)];
        return new double[] {s[0], s[1], s[2]};
    }

    /** The {@code n} placements of a calibration set for {@code cam}; after six they repeat. */
    public static List<Placement> plan(CameraParams cam, int n) {
        List<Placement> out = new ArrayList<>(n);
        for (int i = 0; i < n; i++) out.add(placement(cam, i));
        return out;
    }

    /** Placement {@code i} of the plan. */
    public static Placement placement(CameraParams cam, int i) {
        double[] s = SPREAD[Math.floorMod(i, SPREAD.length)];
        double z = s[3] > 0 ? BLOCK_M : 0;
        return at(cam, s[0], s[1], s[2], z);
    }

    /** A sheet at a fraction of the footprint; the footprint is smaller on a raised plane. */
    public static Placement at(CameraParams cam, double fx, double fy, double yawDeg, double z) {
        double[] fp = footprint(cam);
        double shrink = (cam.heightM() - z) / cam.heightM();
        return new Placement(fp[0] + fx * fp[2] * shrink, fp[1] + fy * fp[3] * shrink, yawDeg, z);
    }

    /**
     * The renderer's input for the sheet printed on {@code page} (the paper centred as the print puts
     * it, below the grid's centre). {@code lightPrint}: white markers on a black panel; else black on white.
     */
    public static SheetRenderer.Spec spec(CalibrationSheet sheet, CameraParams cam, Placement p, boolean lightPrint, long seed) {
        List<SheetRenderer.SheetMarker> ms = new ArrayList<>();
        for (CalibrationSheet.Placed m : sheet.markers()) ms.add(new SheetRenderer.SheetMarker(m.side(), m.x(), m.y()));
        PageSize page = sheet.page();
        double gh = CalibrationSheet.gridSize()[1] * 1000;
        double offY = (page.heightMm / 2 - (PageSize.MARGIN_MM + gh / 2)) / 1000; // page centre below the grid centre
        return new SheetRenderer.Spec(cam, ms, sheet.module(), page.widthMm / 1000, page.heightMm / 1000,
                0, -offY, p.x(), p.y(), p.yawDeg(), p.z(), lightPrint, 4, 1.0, 0.4, seed);
    }

    public static SheetRenderer.Result render(CalibrationSheet sheet, CameraParams cam, Placement p, boolean lightPrint, long seed) {
        return SheetRenderer.render(spec(sheet, cam, p, lightPrint, seed));
    }
}

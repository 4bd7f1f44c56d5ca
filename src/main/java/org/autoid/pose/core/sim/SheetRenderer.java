package org.autoid.pose.core.sim;

import org.autoid.pose.core.geometry.CameraParams;
import org.autoid.pose.core.geometry.ExactCamera;
import org.autoid.pose.core.geometry.Vec3;
import org.autoid.pose.core.vision.image.RgbU8;

import java.util.ArrayList;
import java.util.List;
import java.util.Objects;
import java.util.SplittableRandom;

/**
 * Renders a flat printed sheet of markers lying on the table (a calibration view) through a camera,
 * by the same machinery as {@link SceneRenderer}: every pixel centre's undistorted ray from the
 * shared {@link RayTable}, cast from the optical centre onto the sheet's plane z = {@code z}; pixels
 * whose surface/colour class differs from a neighbour's are re-integrated with s × s stratified
 * samples (inverting the lens per sample); then the renderer's {@link Effects} (blur, noise,
 * quantization). The ground truth is each marker's four outer corners through
 * {@link ExactCamera#project}.
 *
 * <p>Simplification: the background around the paper is a uniform table at the sheet's own height,
 * so a view "on a block" shows no block edges; the geometry of the sheet, which is all the
 * calibration uses, is exact.
 */
public final class SheetRenderer {
    private SheetRenderer() {}

    /** A marker on the sheet: side code, centre (sheet frame, metres); its x axis is the sheet's +X. */
    public record SheetMarker(int side, double x, double y) {}

    /**
     * @param camera      the camera
     * @param markers     the sheet's markers
     * @param moduleM     their module (metres)
     * @param paperW      paper size (metres) along the sheet's X
     * @param paperH      paper size along Y; the paper is centred on the sheet origin plus (paperOffX, paperOffY)
     * @param sheetX      sheet origin in the world (metres)
     * @param sheetYawDeg sheet +X in the world, counter-clockwise from world +x
     * @param sheetZ      height of the sheet's plane (0 = on the table)
     * @param lightPrint  true: white markers on a black panel covering the grid; false: black markers on white paper
     */
    public record Spec(CameraParams camera, List<SheetMarker> markers, double moduleM, double paperW, double paperH,
                       double paperOffX, double paperOffY, double sheetX, double sheetY, double sheetYawDeg, double sheetZ,
                       boolean lightPrint, int supersampling, double noiseSigma, double blurSigma, long seed) {
        public Spec {
            Objects.requireNonNull(camera);
            markers = List.copyOf(markers);
            if (supersampling < 1 || supersampling > 16) throw new IllegalArgumentException("supersampling must be 1..16");
        }
    }

    /** Image and, per marker in input order, its outer corners (u, v pairs of (-3.5,-1.5), (3.5,-1.5), (3.5,1.5), (-3.5,1.5)), or null when a corner is outside the image. */
    public record Result(RgbU8 image, List<double[]> corners) {}

    private static final float TABLE = 120, PAPER = 235, INK = 25;

    public static Result render(Spec s) {
        CameraParams p = s.camera();
        int w = p.width(), h = p.height();
        ExactCamera cam = new ExactCamera(p);
        Vec3 r = cam.right(), d = cam.down(), f = cam.axis();
        double yaw = Math.toRadians(s.sheetYawDeg()), cs = Math.cos(yaw), sn = Math.sin(yaw);
        double u = s.moduleM();
        int n = s.markers().size();
        double[] mx = new double[n], my = new double[n];
        int[] code = new int[n];
        for (int i = 0; i < n; i++) { mx[i] = s.markers().get(i).x(); my[i] = s.markers().get(i).y(); code[i] = MarkerPattern.code(s.markers().get(i).side()); }
        // Panel under light print: the markers' bounding box plus 1u.
        double bx0 = Double.MAX_VALUE, bx1 = -Double.MAX_VALUE, by0 = Double.MAX_VALUE, by1 = -Double.MAX_VALUE;
        for (int i = 0; i < n; i++) { bx0 = Math.min(bx0, mx[i] - 4.5 * u); bx1 = Math.max(bx1, mx[i] + 4.5 * u); by0 = Math.min(by0, my[i] - 2.5 * u); by1 = Math.max(by1, my[i] + 2.5 * u); }
        final double fbx0 = bx0, fbx1 = bx1, fby0 = by0, fby1 = by1;
        float lit = s.lightPrint() ? PAPER : INK, unlit = s.lightPrint() ? INK : PAPER;
        double camZ = p.heightM(), z = s.sheetZ();
        // Sampler: normalized ray → grey, key.
        float[] grey = new float[1];
        java.util.function.ToIntBiFunction<Double, Double> sample = (xn, yn) -> {
            double wx = r.x() * xn + d.x() * yn + f.x(), wy = r.y() * xn + d.y() * yn + f.y(), wz = r.z() * xn + d.z() * yn + f.z();
            if (wz >= 0) { grey[0] = 0; return -1; }
            double t = (z - camZ) / wz;
            double px = t * wx - s.sheetX(), py = t * wy - s.sheetY();
            double sx = cs * px + sn * py, sy = -sn * px + cs * py; // world → sheet frame
            if (Math.abs(sx - s.paperOffX()) > s.paperW() / 2 || Math.abs(sy - s.paperOffY()) > s.paperH() / 2) { grey[0] = TABLE; return 0; }
            for (int i = 0; i < n; i++) {
                double ax = (sx - mx[i]) / u, ay = (sy - my[i]) / u;
                if (Math.abs(ax) > 3.5 || Math.abs(ay) > 1.5) continue;
                int cls = MarkerPattern.classify(ax, ay, code[i]);
                grey[0] = cls == MarkerPattern.LIGHT ? lit : unlit;
                return 8 + 4 * i + cls;
            }
            boolean panel = s.lightPrint() && sx >= fbx0 && sx <= fbx1 && sy >= fby0 && sy <= fby1;
            grey[0] = panel ? INK : PAPER;
            return panel ? 2 : 1;
        };
        RayTable rays = RayTable.of(new RayTable.Key(w, h, p.cx(), p.cy(), p.fx(), p.fy(), p.lensK()));
        float[] img = new float[w * h * 3];
        int[] key = new int[w * h];
        for (int i = 0; i < w * h; i++) {
            key[i] = sample.applyAsInt(rays.xn[i], rays.yn[i]);
            img[3 * i] = img[3 * i + 1] = img[3 * i + 2] = grey[0];
        }
        int ss = s.supersampling();
        if (ss > 1) {
            for (int j = 0; j < h; j++)
                for (int x = 0; x < w; x++) {
                    int i = j * w + x;
                    boolean edge = false;
                    for (int dy = -1; dy <= 1 && !edge; dy++)
                        for (int dx = -1; dx <= 1; dx++) {
                            int xx = x + dx, yy = j + dy;
                            if (xx < 0 || yy < 0 || xx >= w || yy >= h) continue;
                            if (key[yy * w + xx] != key[i]) { edge = true; break; }
                        }
                    if (!edge) continue;
                    float acc = 0;
                    for (int sy = 0; sy < ss; sy++)
                        for (int sx = 0; sx < ss; sx++) {
                            double[] q = RayTable.undistort(x + (sx + 0.5) / ss, j + (sy + 0.5) / ss, p.cx(), p.cy(), p.fx(), p.fy(), p.lensK());
                            sample.applyAsInt(q[0], q[1]);
                            acc += grey[0];
                        }
                    img[3 * i] = img[3 * i + 1] = img[3 * i + 2] = acc / (ss * ss);
                }
        }
        if (s.blurSigma() > 0) Effects.gaussianBlur(img, w, h, s.blurSigma());
        RgbU8 out = Effects.finish(img, w, h, 1, s.noiseSigma(), new SplittableRandom(s.seed()));
        List<double[]> corners = new ArrayList<>(n);
        double[][] cs4 = {{-3.5, -1.5}, {3.5, -1.5}, {3.5, 1.5}, {-3.5, 1.5}};
        for (int i = 0; i < n; i++) {
            double[] c = new double[8];
            boolean ok = true;
            for (int k = 0; k < 4; k++) {
                Vec3 wp = sheetToWorld(mx[i] + cs4[k][0] * u, my[i] + cs4[k][1] * u, s.sheetX(), s.sheetY(), yaw, z);
                double[] px = cam.project(wp);
                if (px == null || px[0] < 0 || px[1] < 0 || px[0] > w || px[1] > h) { ok = false; break; }
                c[2 * k] = px[0]; c[2 * k + 1] = px[1];
            }
            corners.add(ok ? c : null);
        }
        return new Result(out, corners);
    }

    /** Sheet-frame point (metres) → world, for a sheet at (x, y, yaw radians) in the plane z. */
    public static Vec3 sheetToWorld(double sx, double sy, double x, double y, double yawRad, double z) {
        double c = Math.cos(yawRad), s = Math.sin(yawRad);
        return new Vec3(x + c * sx - s * sy, y + s * sx + c * sy, z);
    }
}

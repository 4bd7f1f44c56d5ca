package org.autoid.pose.core.calib;

import org.apache.commons.math3.fitting.leastsquares.LeastSquaresBuilder;
import org.apache.commons.math3.fitting.leastsquares.LeastSquaresOptimizer;
import org.apache.commons.math3.fitting.leastsquares.LevenbergMarquardtOptimizer;
import org.apache.commons.math3.fitting.leastsquares.MultivariateJacobianFunction;
import org.apache.commons.math3.linear.Array2DRowRealMatrix;
import org.apache.commons.math3.linear.ArrayRealVector;
import org.apache.commons.math3.linear.SingularValueDecomposition;
import org.apache.commons.math3.linear.RealMatrix;
import org.apache.commons.math3.linear.RealVector;
import org.apache.commons.math3.util.Pair;
import org.autoid.pose.core.calib.CalibrationException.Reason;
import org.autoid.pose.core.calib.CalibrationException.Setting;
import org.autoid.pose.core.geometry.CameraParams;
import org.autoid.pose.core.geometry.ExactCamera;
import org.autoid.pose.core.geometry.Vec3;
import org.autoid.pose.core.sim.SheetRenderer;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;

/**
 * Fits geometry.md's exact camera model to views of the calibration sheet lying flat on the table,
 * by Levenberg–Marquardt (Commons Math) on the reprojection error of every identified marker's four
 * outer corners.
 *
 * <p>Parameters. Shared by all views: {@code height_m}, {@code tilt_x_deg}, {@code tilt_y_deg}, one
 * field of view {@code fov_x_deg} (square pixels: {@code fov_y_deg} follows from the image aspect —
 * with a plane seen from nearly straight above, separate x and y focal lengths could not be told
 * from the slight foreshortening that the tilt causes), {@code lens_k}, and optionally the principal
 * point (off by default: on one plane it trades off against the tilt). Per view: the sheet's x, y and
 * yaw on the table (the world origin is below the camera, so where the sheet lies is unknown),
 * unless {@code sheetOrigin} fixes the first view's.
 *
 * <p>Refusals ({@link CalibrationException}): a view with fewer than {@value #MIN_MARKERS_PER_VIEW}
 * identified markers; fewer than {@value #MIN_MARKERS} in all; k fitted from a single view; a
 * reprojection RMS above {@code maxRmsPx} (sheet not flat, or markers misread); a parameter whose
 * standard uncertainty exceeds its limit (the views do not constrain it: typically height against
 * field of view when the camera looks almost straight down — fix one of them, or add views with the
 * sheet raised by a known height).
 */
public final class CameraCalibrator {
    public static final int MIN_MARKERS_PER_VIEW = 4, MIN_MARKERS = 12;
    /** Corner noise (px, per coordinate) assumed at least when estimating uncertainties: about the detector's sub-pixel accuracy. */
    public static final double NOISE_FLOOR_PX = 0.1;

    /** One image's identified markers: sheet marker and its detected corners (8 numbers, reading order). */
    public record View(String name, List<Corners> markers, double sheetZ) {
        public View { markers = List.copyOf(markers); }
    }

    public record Corners(CalibrationSheet.Placed marker, double[] corners) {}

    /**
     * @param fixedK       null: fit k; a number: keep k there
     * @param fixedHeightM null: fit; a number: keep (a tape-measured height)
     * @param fixedFovDeg  null: fit; a number: keep
     * @param sheetOrigin  null, or the first view's sheet (x m, y m, yaw deg), kept fixed
     */
    public record Options(Double fixedK, Double fixedHeightM, Double fixedFovDeg, boolean fitPrincipalPoint, double[] sheetOrigin,
                          double maxRmsPx, double maxSigmaHeightM, double maxSigmaDeg, double maxSigmaK) {
        public static Options defaults() { return new Options(null, null, null, false, null, 0.5, 0.002, 0.2, 0.02); }
        public Options withFixedK(Double k) { return new Options(k, fixedHeightM, fixedFovDeg, fitPrincipalPoint, sheetOrigin, maxRmsPx, maxSigmaHeightM, maxSigmaDeg, maxSigmaK); }
        public Options withSheetOrigin(double[] o) { return new Options(fixedK, fixedHeightM, fixedFovDeg, fitPrincipalPoint, o, maxRmsPx, maxSigmaHeightM, maxSigmaDeg, maxSigmaK); }
        public Options withMaxRms(double r) { return new Options(fixedK, fixedHeightM, fixedFovDeg, fitPrincipalPoint, sheetOrigin, r, maxSigmaHeightM, maxSigmaDeg, maxSigmaK); }
        public Options withPrincipalPoint(boolean b) { return new Options(fixedK, fixedHeightM, fixedFovDeg, b, sheetOrigin, maxRmsPx, maxSigmaHeightM, maxSigmaDeg, maxSigmaK); }
        public Options withFixedHeight(Double h) { return new Options(fixedK, h, fixedFovDeg, fitPrincipalPoint, sheetOrigin, maxRmsPx, maxSigmaHeightM, maxSigmaDeg, maxSigmaK); }
        public Options withFixedFov(Double f) { return new Options(fixedK, fixedHeightM, f, fitPrincipalPoint, sheetOrigin, maxRmsPx, maxSigmaHeightM, maxSigmaDeg, maxSigmaK); }
    }

    /**
     * @param sigma      standard uncertainties of the fitted parameters (keys: height_m, tilt_x_deg, tilt_y_deg, fov_x_deg, lens_k, cx, cy)
     * @param sheetPoses per view: sheet x (m), y (m), yaw (deg) on the table
     * @param viewRmsPx  per view: reprojection RMS (px)
     * @param residuals  per view, per identified marker in the view's order: detected and fitted corners
     */
    public record Result(CameraParams camera, double rmsPx, double maxErrorPx, Map<String, Double> sigma,
                         List<double[]> sheetPoses, List<Double> viewRmsPx, int markers, int iterations,
                         List<List<MarkerResidual>> residuals) {
        public Result {
            List<List<MarkerResidual>> r = new ArrayList<>();
            for (List<MarkerResidual> v : residuals) r.add(List.copyOf(v));
            residuals = List.copyOf(r);
        }
    }

    /**
     * One identified marker after the fit: its detected corners and where the fitted camera puts them
     * (8 numbers each, the four outer corners in reading order), so a view can draw the residuals.
     */
    public record MarkerResidual(CalibrationSheet.Placed marker, double[] observed, double[] predicted) {
        public MarkerResidual {
            observed = observed.clone();
            predicted = predicted.clone();
        }

        @Override public double[] observed() { return observed.clone(); }
        @Override public double[] predicted() { return predicted.clone(); }

        /** Reprojection error of corner {@code k} (0..3), pixels. */
        public double errorPx(int k) { return Math.hypot(predicted[2 * k] - observed[2 * k], predicted[2 * k + 1] - observed[2 * k + 1]); }

        public double maxErrorPx() {
            double m = 0;
            for (int k = 0; k < 4; k++) m = Math.max(m, errorPx(k));
            return m;
        }
    }

    // Global parameter slots.
    static final int H = 0, TX = 1, TY = 2, FOV = 3, K = 4, CX = 5, CY = 6, NG = 7;
    static final String[] NAMES = {"height_m", "tilt_x_deg", "tilt_y_deg", "fov_x_deg", "lens_k", "cx", "cy"};
    static final double[] STEP = {1e-6, 1e-5, 1e-5, 1e-5, 1e-6, 1e-4, 1e-4};

    public static Result calibrate(int width, int height, List<View> views, Options o) {
        if (views.isEmpty()) throw new CalibrationException(Reason.NO_VIEWS, "no views");
        int total = 0;
        for (View v : views) {
            if (v.markers().size() < MIN_MARKERS_PER_VIEW)
                throw new CalibrationException(Reason.TOO_FEW_MARKERS_IN_VIEW, String.format(Locale.ROOT, "%s: only %d sheet marker(s) identified, need at least %d: the sheet must be in view, flat and sharp",
                        v.name(), v.markers().size(), MIN_MARKERS_PER_VIEW));
            total += v.markers().size();
        }
        if (total < MIN_MARKERS)
            throw new CalibrationException(Reason.TOO_FEW_MARKERS, String.format(Locale.ROOT, "only %d sheet markers identified in all, need at least %d: take more views", total, MIN_MARKERS));
        if (o.fixedK() == null && views.size() < 2)
            throw CalibrationException.of(Reason.ONE_VIEW_FOR_LENS_K, "one view cannot fix the lens k: it trades off against the sheet's place and the field of view;"
                    + " take at least two views with the sheet in different places (better: one near each corner of the image), or keep k fixed with ",
                    Setting.LENS_K);
        Model m = new Model(width, height, views, o);
        // Start at a 50° field of view; only if that fit is poor, also from 30° and 70° (the fov is
        // the least well conditioned parameter), keeping the best.
        Fit best = null;
        double[] starts = o.fixedFovDeg() != null ? new double[] {o.fixedFovDeg()} : new double[] {50, 30, 70};
        for (double fov0 : starts) {
            Fit f = m.fit(fov0);
            if (f != null && (best == null || f.cost < best.cost)) best = f;
            if (best != null && m.rms(best) <= o.maxRmsPx()) break;
        }
        if (best == null)
            throw CalibrationException.of(Reason.NOT_CONVERGED, "the fit did not converge: are these views of the calibration sheet for this ", Setting.SHEET, "?");
        return m.result(best);
    }

    record Fit(double[] p, double cost, int iterations, RealMatrix jacobian) {}

    static final class Model {
        final int w, h;
        final List<View> views;
        final Options o;
        final double[] full; // globals then 3 per view
        final List<Integer> free = new ArrayList<>();
        final int nObs;

        Model(int w, int h, List<View> views, Options o) {
            this.w = w; this.h = h; this.views = views; this.o = o;
            full = new double[NG + 3 * views.size()];
            full[CX] = w / 2.0; full[CY] = h / 2.0;
            if (o.fixedK() != null) full[K] = o.fixedK();
            if (o.fixedHeightM() != null) full[H] = o.fixedHeightM();
            for (int g = 0; g < NG; g++) {
                boolean fixed = (g == K && o.fixedK() != null) || (g == H && o.fixedHeightM() != null) || (g == FOV && o.fixedFovDeg() != null)
                        || ((g == CX || g == CY) && !o.fitPrincipalPoint());
                if (!fixed) free.add(g);
            }
            for (int v = 0; v < views.size(); v++) {
                if (v == 0 && o.sheetOrigin() != null) {
                    full[NG] = o.sheetOrigin()[0]; full[NG + 1] = o.sheetOrigin()[1]; full[NG + 2] = Math.toRadians(o.sheetOrigin()[2]);
                    continue;
                }
                for (int i = 0; i < 3; i++) free.add(NG + 3 * v + i);
            }
            int n = 0;
            for (View v : views) n += 8 * v.markers().size();
            nObs = n;
        }

        CameraParams camera(double[] p) {
            double fov = p[FOV];
            return new CameraParams(w, h, p[H], fov, CameraParams.squarePixelFovY(fov, w, h), p[TX], p[TY], p[K], p[CX], p[CY]);
        }

        /** Predicted corners (u, v), all views in order; null when the parameters are outside the model's range. */
        double[] predict(double[] p) {
            ExactCamera cam;
            try {
                cam = new ExactCamera(camera(p));
            } catch (IllegalArgumentException e) {
                return null;
            }
            double[] out = new double[nObs];
            int i = 0;
            double[][] cs = {{-3.5, -1.5}, {3.5, -1.5}, {3.5, 1.5}, {-3.5, 1.5}};
            double u = CalibrationSheet.MODULE_M;
            for (int v = 0; v < views.size(); v++) {
                View view = views.get(v);
                double x = p[NG + 3 * v], y = p[NG + 3 * v + 1], yaw = p[NG + 3 * v + 2];
                for (Corners c : view.markers()) {
                    for (double[] q : cs) {
                        Vec3 wp = SheetRenderer.sheetToWorld(c.marker().x() + q[0] * u, c.marker().y() + q[1] * u, x, y, yaw, view.sheetZ());
                        double[] px = cam.project(wp);
                        if (px == null) return null;
                        out[i++] = px[0]; out[i++] = px[1];
                    }
                }
            }
            return out;
        }

        double[] observed() {
            double[] out = new double[nObs];
            int i = 0;
            for (View v : views) for (Corners c : v.markers()) for (double d : c.corners()) out[i++] = d;
            return out;
        }

        double[] expand(double[] freeVals) {
            double[] p = full.clone();
            for (int i = 0; i < free.size(); i++) p[free.get(i)] = freeVals[i];
            return p;
        }

        /** Initial sheet poses for a camera guess: marker centres carried onto their plane, then a rigid 2-D fit. */
        void initialise(double[] p) {
            ExactCamera cam = new ExactCamera(camera(p));
            for (int v = 0; v < views.size(); v++) {
                if (v == 0 && o.sheetOrigin() != null) continue;
                View view = views.get(v);
                List<double[]> src = new ArrayList<>(), dst = new ArrayList<>();
                for (Corners c : view.markers()) {
                    double[] k = c.corners();
                    double uc = (k[0] + k[2] + k[4] + k[6]) / 4, vc = (k[1] + k[3] + k[5] + k[7]) / 4;
                    Vec3 wp = cam.pixelToPlane(uc, vc, view.sheetZ());
                    if (wp == null) continue;
                    src.add(new double[] {c.marker().x(), c.marker().y()});
                    dst.add(new double[] {wp.x(), wp.y()});
                }
                double[] r = rigid(src, dst);
                p[NG + 3 * v] = r[0]; p[NG + 3 * v + 1] = r[1]; p[NG + 3 * v + 2] = r[2];
            }
        }

        Fit fit(double fov0) {
            double[] p = full.clone();
            p[FOV] = fov0;
            if (o.fixedHeightM() == null) {
                // Height from the marker size at the focal length guessed: h ≈ f · u / module_px.
                double mpx = 0; int n = 0;
                for (View v : views) for (Corners c : v.markers()) {
                    double[] k = c.corners();
                    mpx += (Math.hypot(k[2] - k[0], k[3] - k[1]) + Math.hypot(k[4] - k[6], k[5] - k[7])) / 14; n++;
                }
                mpx /= n;
                double f = (w / 2.0) / Math.tan(Math.toRadians(fov0) / 2);
                p[H] = f * CalibrationSheet.MODULE_M / mpx;
            }
            try {
                initialise(p);
            } catch (IllegalArgumentException e) {
                return null;
            }
            double[] start = new double[free.size()];
            for (int i = 0; i < start.length; i++) start[i] = p[free.get(i)];
            double[] obs = observed();
            MultivariateJacobianFunction fn = point -> {
                double[] x = point.toArray();
                double[] y0 = predictOrFar(expand(x));
                double[][] jac = new double[nObs][x.length];
                for (int j = 0; j < x.length; j++) {
                    double st = free.get(j) < NG ? STEP[free.get(j)] : 1e-6;
                    double[] xp = x.clone(), xm = x.clone();
                    xp[j] += st; xm[j] -= st;
                    double[] yp = predictOrFar(expand(xp)), ym = predictOrFar(expand(xm));
                    for (int i = 0; i < nObs; i++) jac[i][j] = (yp[i] - ym[i]) / (2 * st);
                }
                return new Pair<>(new ArrayRealVector(y0, false), new Array2DRowRealMatrix(jac, false));
            };
            try {
                LeastSquaresOptimizer.Optimum opt = new LevenbergMarquardtOptimizer()
                        .withCostRelativeTolerance(1e-12).withParameterRelativeTolerance(1e-12)
                        .optimize(new LeastSquaresBuilder().start(start).model(fn).target(obs)
                                .maxEvaluations(2000).maxIterations(500).build());
                double[] best = expand(opt.getPoint().toArray());
                if (predict(best) == null) return null;
                return new Fit(best, opt.getCost(), opt.getIterations(), opt.getJacobian());
            } catch (RuntimeException e) {
                if (Boolean.getBoolean("pose.calib.debug")) e.printStackTrace();
                return null;
            }
        }

        /** Reprojection RMS (px per corner) of a fit. */
        double rms(Fit f) { return Math.sqrt(2 * f.cost * f.cost / nObs); }

        double[] predictOrFar(double[] p) {
            double[] y = predict(p);
            if (y != null) return y;
            double[] far = new double[nObs];
            java.util.Arrays.fill(far, 1e6);
            return far;
        }

        Result result(Fit f) {
            double[] pred = predict(f.p), obs = observed();
            double ss = 0, maxE = 0;
            List<Double> viewRms = new ArrayList<>();
            List<List<MarkerResidual>> residuals = new ArrayList<>();
            int i = 0;
            String worst = "";
            for (View v : views) {
                double vs = 0;
                List<MarkerResidual> vr = new ArrayList<>();
                for (Corners c : v.markers()) {
                    vr.add(new MarkerResidual(c.marker(), java.util.Arrays.copyOfRange(obs, i, i + 8), java.util.Arrays.copyOfRange(pred, i, i + 8)));
                    for (int k = 0; k < 4; k++, i += 2) {
                        double e2 = sq(pred[i] - obs[i]) + sq(pred[i + 1] - obs[i + 1]);
                        vs += e2;
                        if (Math.sqrt(e2) > maxE) { maxE = Math.sqrt(e2); worst = String.format(Locale.ROOT, "%s, sheet marker %d (side %d)", v.name(), c.marker().index(), c.marker().side()); }
                    }
                }
                viewRms.add(Math.sqrt(vs / (4 * v.markers().size())));
                residuals.add(vr);
                ss += vs;
            }
            double rms = Math.sqrt(ss / (nObs / 2.0));
            if (rms > o.maxRmsPx())
                throw new CalibrationException(Reason.RMS_TOO_HIGH, String.format(Locale.ROOT,
                        "reprojection RMS %.2f px exceeds %.2f px (worst corner %.2f px in %s): the sheet is not flat (lay it on a flat surface, weigh the corners down) or markers were misread",
                        rms, o.maxRmsPx(), maxE, worst));
            // Covariance: σ² (JᵀJ)⁻¹ with σ² = Σr² / (m − n), but at least the detector's corner noise
            // (NOISE_FLOOR_PX per coordinate): near-perfect residuals must not hide a degenerate geometry.
            RealMatrix j = f.jacobian;
            int dof = nObs - free.size();
            double s2 = Math.max(ss / Math.max(1, dof), NOISE_FLOOR_PX * NOISE_FLOOR_PX);
            RealMatrix cov = covariance(j).scalarMultiply(s2);
            Map<String, Double> sigma = new LinkedHashMap<>();
            for (int q = 0; q < free.size(); q++) if (free.get(q) < NG) sigma.put(NAMES[free.get(q)], Math.sqrt(Math.max(0, cov.getEntry(q, q))));
            List<String> loose = new ArrayList<>();
            check(sigma, "height_m", o.maxSigmaHeightM() , 1000, "mm", loose);
            check(sigma, "tilt_x_deg", o.maxSigmaDeg(), 1, "°", loose);
            check(sigma, "tilt_y_deg", o.maxSigmaDeg(), 1, "°", loose);
            check(sigma, "fov_x_deg", o.maxSigmaDeg(), 1, "°", loose);
            check(sigma, "lens_k", o.maxSigmaK(), 1, "", loose);
            if (!loose.isEmpty())
                throw CalibrationException.of(Reason.UNCONSTRAINED, "the views do not constrain the model: " + String.join(", ", loose)
                        + (rms > 2 * NOISE_FLOOR_PX ? String.format(Locale.ROOT, " (with a reprojection RMS of %.2f px, high for a flat sheet: is it flat?)", rms) : "")
                        + ". A camera looking almost straight down sees the same image for a wider lens higher up:"
                        + " fix the height (", Setting.HEIGHT, ", measured) or the field of view (", Setting.FOV,
                        "), or add views with the sheet raised by a known height (", Setting.SHEET_Z, ");"
                        + " spread the views over the whole image for k");
            List<double[]> poses = new ArrayList<>();
            for (int v = 0; v < views.size(); v++)
                poses.add(new double[] {f.p[NG + 3 * v], f.p[NG + 3 * v + 1], org.autoid.pose.core.geometry.Pose.normalizeDeg(Math.toDegrees(f.p[NG + 3 * v + 2]))});
            int markers = 0;
            for (View v : views) markers += v.markers().size();
            return new Result(camera(f.p), rms, maxE, sigma, poses, viewRms, markers, f.iterations, residuals);
        }

        /**
         * (JᵀJ)⁻¹ through the SVD of J with its columns scaled to unit length, so that a rank-deficient
         * geometry (e.g. height against field of view for an untilted camera) shows as an unbounded
         * variance instead of a numerically meaningless inverse.
         */
        static RealMatrix covariance(RealMatrix j) {
            int n = j.getColumnDimension();
            double[] scale = new double[n];
            RealMatrix js = j.copy();
            for (int c = 0; c < n; c++) {
                double norm = j.getColumnVector(c).getNorm();
                scale[c] = norm > 0 ? 1 / norm : 1;
                for (int r = 0; r < j.getRowDimension(); r++) js.multiplyEntry(r, c, scale[c]);
            }
            SingularValueDecomposition svd = new SingularValueDecomposition(js);
            double[] sv = svd.getSingularValues();
            RealMatrix v = svd.getV();
            RealMatrix cov = new Array2DRowRealMatrix(n, n);
            for (int a = 0; a < n; a++)
                for (int b = 0; b < n; b++) {
                    double sum = 0;
                    for (int k = 0; k < sv.length; k++) {
                        double inv = sv[k] > 1e-9 * sv[0] ? 1 / (sv[k] * sv[k]) : 1e30;
                        sum += v.getEntry(a, k) * v.getEntry(b, k) * inv;
                    }
                    cov.setEntry(a, b, sum * scale[a] * scale[b]);
                }
            return cov;
        }

        static void check(Map<String, Double> sigma, String key, double limit, double scale, String unit, List<String> loose) {
            Double s = sigma.get(key);
            if (s != null && !(s <= limit))
                loose.add(s > 1e6 * limit ? key + " unconstrained" : String.format(Locale.ROOT, "%s ±%.3g%s (limit %.3g%s)", key, s * scale, unit, limit * scale, unit));
        }
    }

    static double sq(double x) { return x * x; }

    /** Least-squares rigid 2-D transform (rotation, translation) taking src onto dst: (tx, ty, angle rad). */
    static double[] rigid(List<double[]> src, List<double[]> dst) {
        int n = src.size();
        double sx = 0, sy = 0, dx = 0, dy = 0;
        for (int i = 0; i < n; i++) { sx += src.get(i)[0]; sy += src.get(i)[1]; dx += dst.get(i)[0]; dy += dst.get(i)[1]; }
        sx /= n; sy /= n; dx /= n; dy /= n;
        double a = 0, b = 0;
        for (int i = 0; i < n; i++) {
            double px = src.get(i)[0] - sx, py = src.get(i)[1] - sy, qx = dst.get(i)[0] - dx, qy = dst.get(i)[1] - dy;
            a += px * qx + py * qy; b += px * qy - py * qx;
        }
        double t = Math.atan2(b, a), c = Math.cos(t), s = Math.sin(t);
        return new double[] {dx - (c * sx - s * sy), dy - (s * sx + c * sy), t};
    }
}

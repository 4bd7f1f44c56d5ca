package org.autoid.pose.core.sim;

import org.autoid.pose.core.geometry.BoxDimensions;
import org.autoid.pose.core.geometry.CameraParams;
import org.autoid.pose.core.geometry.ExactCamera;
import org.autoid.pose.core.geometry.Pose;
import org.autoid.pose.core.geometry.Side;
import org.autoid.pose.core.geometry.Vec3;
import org.autoid.pose.core.vision.Polarity;

import java.util.ArrayList;
import java.util.List;
import java.util.SplittableRandom;
import java.util.function.BiFunction;

/**
 * Named, seeded suites of random scenes for accuracy tables. Every suite draws side 1..6 and yaw
 * 0–360° uniformly, and a table position such that the whole up marker with its 1u quiet zone
 * (plus a 2 px margin) is inside the image and the box's footprint on the table is in view.
 * {@code suite(name, count, seed)} is deterministic: same arguments ⇒ the same specs.
 *
 * <p>All suites use the paper rig (320×240, 0.55 m, 40°, 5° tilt, k = -0.05) unless stated, the
 * 0.10 × 0.05 × 0.05 m box with a 5 mm module, and mild realism: optics blur σ 0.5 px, noise σ 2.
 */
public final class SceneSuites {
    private SceneSuites() {}

    public static final String NOMINAL = "nominal", NOISY_JPEG = "noisy-jpeg", SMALL_MODULES = "small-modules",
            STRONG_TILT = "strong-tilt", GRADIENT_SHADOW = "gradient-shadow", MOTION_BLUR = "motion-blur",
            DARK_POLARITY = "dark-polarity", VGA = "vga", CLUTTER = "clutter", EMPTY_TABLE = "empty-table";
    /** Real light (issue 12): highlights beside the marker, over its cells, everything at once, empty tables with highlights. */
    public static final String HIGHLIGHT = "highlight", HIGHLIGHT_CELLS = "highlight-cells", REAL_LIGHT = "real-light",
            EMPTY_HIGHLIGHT = "empty-highlight";

    private static final List<String> NAMES = List.of(NOMINAL, NOISY_JPEG, SMALL_MODULES, STRONG_TILT, GRADIENT_SHADOW,
            MOTION_BLUR, DARK_POLARITY, VGA, CLUTTER, EMPTY_TABLE, HIGHLIGHT, HIGHLIGHT_CELLS, REAL_LIGHT, EMPTY_HIGHLIGHT);

    /** The suite names, in a stable order. */
    public static List<String> names() { return NAMES; }

    /** Suites of tables without the box: every detection in them is a false positive. */
    public static boolean isEmpty(String name) { return name.equals(EMPTY_TABLE) || name.equals(EMPTY_HIGHLIGHT); }

    /** The box of the paper's example with the suites' 5 mm module. */
    public static BoxDimensions paperBox() { return new BoxDimensions(0.10, 0.05, 0.05, 0.005); }

    /**
     * {@code count} specs of the named suite:
     * <ul>
     * <li>{@code nominal} — as above;</li>
     * <li>{@code noisy-jpeg} — noise σ 6–10, blur 0.7, {@code jpegQuality} 70 (applied by the image adapter);</li>
     * <li>{@code small-modules} — module chosen per scene so the up marker's module is ≈ 3.5 px (±0.2);</li>
     * <li>{@code strong-tilt} — tilt_x ±15–20°, tilt_y −5–5°;</li>
     * <li>{@code gradient-shadow} — gradient strength 0.2–0.5, a shadow band 15–80 px wide, darkness 0.3–0.6,
     *     through the marker half of the time;</li>
     * <li>{@code motion-blur} — 2–8 px in a random direction;</li>
     * <li>{@code dark-polarity} — dark marker on a light label;</li>
     * <li>{@code vga} — 640×480, blur 0.8;</li>
     * <li>{@code clutter} — nominal plus 4 rectangles, 2 light bars, 3 text blocks on the table;</li>
     * <li>{@code empty-table} — no box, the same clutter (every detection is a false positive);</li>
     * <li>{@code highlight} — a specular highlight beside the marker (beyond an end, a long edge or a
     *     corner, touching the frame, never over the cells; {@link RealLight#besideMarker}), either polarity;</li>
     * <li>{@code highlight-cells} — a highlight over the cell window ({@link RealLight#overCells}), either polarity;</li>
     * <li>{@code real-light} — gradient 0.1–0.3, vignetting 0.2–0.4, a highlight beside the marker, a second
     *     box with a 7 mm module, noise σ 3–5, JPEG 80, a hand over part of the box off the marker;</li>
     * <li>{@code empty-highlight} — no box; clutter, a highlight anywhere, vignetting 0.2–0.4.</li>
     * </ul>
     * The real-light suites take 640×480 and larger with blur 0.8, as {@code vga} does.
     */
    public static List<SceneSpec> suite(String name, int count, long seed) { return suite(name, count, seed, 0, 0); }

    /**
     * As {@link #suite(String, int, long)}, with the paper rig's camera at {@code width × height}
     * (same field of view); 0 × 0 keeps each suite's own size.
     */
    public static List<SceneSpec> suite(String name, int count, long seed, int width, int height) {
        if (count < 0) throw new IllegalArgumentException("count must be >= 0");
        if (!NAMES.contains(name)) throw new IllegalArgumentException("no suite '" + name + "'; suites are " + NAMES);
        // Mix the seed and the suite name, so that suites with the same seed do not share scenes.
        SplittableRandom rng = new SplittableRandom(new SplittableRandom(seed).nextLong() ^ (0xC2B2AE3D27D4EB4FL * (name.hashCode() + 1L)));
        List<SceneSpec> out = new ArrayList<>(count);
        for (int i = 0; i < count; i++) out.add(one(name, rng.split(), width, height));
        return out;
    }

    public static List<SceneSpec> nominal(int count, long seed) { return suite(NOMINAL, count, seed); }
    public static List<SceneSpec> noisyJpeg(int count, long seed) { return suite(NOISY_JPEG, count, seed); }
    public static List<SceneSpec> smallModules(int count, long seed) { return suite(SMALL_MODULES, count, seed); }
    public static List<SceneSpec> strongTilt(int count, long seed) { return suite(STRONG_TILT, count, seed); }
    public static List<SceneSpec> gradientShadow(int count, long seed) { return suite(GRADIENT_SHADOW, count, seed); }
    public static List<SceneSpec> motionBlur(int count, long seed) { return suite(MOTION_BLUR, count, seed); }
    public static List<SceneSpec> darkPolarity(int count, long seed) { return suite(DARK_POLARITY, count, seed); }
    public static List<SceneSpec> vga(int count, long seed) { return suite(VGA, count, seed); }

    private static SceneSpec one(String name, SplittableRandom rng, int width, int height) {
        CameraParams cam = CameraParams.paperRig();
        if (width > 0 && height > 0) cam = cam.withSize(width, height);
        BoxDimensions box = paperBox();
        Side side = Side.of(rng.nextInt(1, 7));
        double yaw = rng.nextDouble(0, 360);
        SceneSpec.Builder b = SceneSpec.builder().noiseSigma(2).blurSigma(0.5).seed(rng.nextLong());
        switch (name) {
            case NOISY_JPEG -> b.noiseSigma(rng.nextDouble(6, 10)).blurSigma(0.7).jpegQuality(70);
            case SMALL_MODULES -> {
                double px = 3.5 + rng.nextDouble(-0.2, 0.2);
                double dist = cam.heightM() - side.verticalExtent(box);
                box = new BoxDimensions(0.10, 0.05, 0.05, px * dist / cam.fx());
            }
            case STRONG_TILT -> {
                double tx = rng.nextDouble(15, 20) * (rng.nextBoolean() ? 1 : -1), ty = rng.nextDouble(-5, 5);
                cam = CameraParams.of(cam.width(), cam.height(), cam.heightM(), cam.fovXDeg(), cam.fovYDeg(), tx, ty, cam.lensK());
            }
            case GRADIENT_SHADOW -> b.gradient(rng.nextDouble(0.2, 0.5), rng.nextDouble(0, 360));
            case MOTION_BLUR -> b.motion(rng.nextDouble(2, 8), rng.nextDouble(0, 360));
            case DARK_POLARITY -> b.polarity(Polarity.DARK);
            case VGA -> { cam = cam.withSize(640, 480); b.blurSigma(0.8); }
            case CLUTTER, EMPTY_TABLE -> b.clutter(4, 2, 3);
            case HIGHLIGHT, HIGHLIGHT_CELLS -> b.polarity(rng.nextBoolean() ? Polarity.LIGHT : Polarity.DARK);
            case REAL_LIGHT -> b.gradient(rng.nextDouble(0.1, 0.3), rng.nextDouble(0, 360)).vignetting(rng.nextDouble(0.2, 0.4))
                    .noiseSigma(rng.nextDouble(3, 5)).jpegQuality(80);
            case EMPTY_HIGHLIGHT -> b.clutter(4, 2, 3).vignetting(rng.nextDouble(0.2, 0.4));
            default -> { }
        }
        boolean realLight = name.equals(HIGHLIGHT) || name.equals(HIGHLIGHT_CELLS) || name.equals(REAL_LIGHT) || name.equals(EMPTY_HIGHLIGHT);
        if (realLight && cam.width() >= 640) b.blurSigma(0.8);
        b.camera(cam).box(box);
        double[] xy = placeMarkerInFrame(cam, box, side, yaw, rng);
        b.resting(side, xy[0], xy[1], yaw);
        if (name.equals(EMPTY_TABLE)) b.boxVisible(false);
        switch (name) {
            case HIGHLIGHT -> b.highlight(RealLight.besideMarker(b.build(), RealLight.Beside.values()[rng.nextInt(3)], rng));
            case HIGHLIGHT_CELLS -> b.highlight(RealLight.overCells(b.build(), rng));
            case REAL_LIGHT -> {
                SceneSpec tmp = b.build();
                b.highlight(RealLight.besideMarker(tmp, RealLight.Beside.values()[rng.nextInt(3)], rng));
                b.hand(RealLight.handOffMarker(tmp, rng));
                b.secondBox(RealLight.secondBox(tmp, rng));
            }
            case EMPTY_HIGHLIGHT -> {
                b.highlight(RealLight.anywhere(cam, SceneRenderer.groundTruth(b.build()).modulePx(), rng));
                b.boxVisible(false);
            }
            default -> { }
        }
        if (name.equals(GRADIENT_SHADOW)) {
            SceneSpec tmp = b.build();
            GroundTruth gt = SceneRenderer.groundTruth(tmp);
            double u, v;
            if (rng.nextBoolean()) { u = gt.centreU() + rng.nextDouble(-20, 20); v = gt.centreV() + rng.nextDouble(-20, 20); }
            else { u = rng.nextDouble(0, cam.width()); v = rng.nextDouble(0, cam.height()); }
            b.shadow(new SceneSpec.ShadowBand(u, v, rng.nextDouble(0, 180), rng.nextDouble(15, 80), rng.nextDouble(0.3, 0.6)));
        }
        return b.build();
    }

    /**
     * A table position (x, y) where the up marker, its 1u quiet zone and a 2 px margin project inside
     * the image and the box's four footprint corners on the table are in view. Rejection sampling
     * over the table area seen at the up face's height.
     */
    public static double[] placeMarkerInFrame(CameraParams cam, BoxDimensions box, Side side, double yawDeg, SplittableRandom rng) {
        ExactCamera ec = new ExactCamera(cam);
        double e = side.verticalExtent(box);
        double x0 = Double.MAX_VALUE, x1 = -Double.MAX_VALUE, y0 = Double.MAX_VALUE, y1 = -Double.MAX_VALUE;
        for (double[] uv : new double[][] {{0, 0}, {cam.width(), 0}, {0, cam.height()}, {cam.width(), cam.height()},
                {cam.width() / 2.0, 0}, {cam.width() / 2.0, cam.height()}, {0, cam.height() / 2.0}, {cam.width(), cam.height() / 2.0}}) {
            Vec3 p = ec.pixelToPlane(uv[0], uv[1], e);
            if (p == null) continue;
            x0 = Math.min(x0, p.x()); x1 = Math.max(x1, p.x()); y0 = Math.min(y0, p.y()); y1 = Math.max(y1, p.y());
        }
        for (int tries = 0; tries < 10_000; tries++) {
            double x = rng.nextDouble(x0, x1), y = rng.nextDouble(y0, y1);
            if (fits(ec, box, Pose.resting(box, side, x, y, yawDeg), 2)) return new double[] {x, y};
        }
        throw new IllegalStateException("no position keeps the " + side + " marker in the frame (box " + box + ", camera " + cam + ")");
    }

    /** Whether the up marker with its quiet zone lies inside the image with {@code marginPx}, and the box's footprint is in view. */
    public static boolean fits(ExactCamera cam, BoxDimensions box, Pose pose, double marginPx) {
        int w = cam.params().width(), h = cam.params().height();
        Side s = pose.sideUp();
        double u = box.module(), half = s.verticalExtent(box) / 2;
        BiFunction<Double, Double, double[]> proj = (mx, my) -> cam.project(pose.toWorld(
                s.normal.times(half).plus(s.markerAxis.times(mx * u)).plus(s.markerYAxis().times(my * u))));
        double[][] cs = {{-4.5, -2.5}, {4.5, -2.5}, {4.5, 2.5}, {-4.5, 2.5}}; // outer rectangle + 1u quiet zone
        for (int e = 0; e < 4; e++) {
            double[] p0 = cs[e], p1 = cs[(e + 1) % 4];
            for (int k = 0; k <= 8; k++) {
                double t = k / 8.0;
                double[] p = proj.apply(p0[0] + t * (p1[0] - p0[0]), p0[1] + t * (p1[1] - p0[1]));
                if (p == null || p[0] < marginPx || p[1] < marginPx || p[0] > w - marginPx || p[1] > h - marginPx) return false;
            }
        }
        // Footprint: the box corners on the table (world z = 0).
        for (int sx = -1; sx <= 1; sx += 2)
            for (int sy = -1; sy <= 1; sy += 2)
                for (int sz = -1; sz <= 1; sz += 2) {
                    Vec3 c = pose.toWorld(new Vec3(sx * box.length() / 2, sy * box.width() / 2, sz * box.height() / 2));
                    if (c.z() > 1e-9) continue;
                    double[] p = cam.project(c);
                    if (p == null || p[0] < 0 || p[1] < 0 || p[0] > w || p[1] > h) return false;
                }
        return true;
    }

}

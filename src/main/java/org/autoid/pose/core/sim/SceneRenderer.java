package org.autoid.pose.core.sim;

import org.autoid.pose.core.geometry.BoxDimensions;
import org.autoid.pose.core.geometry.CameraParams;
import org.autoid.pose.core.geometry.ExactCamera;
import org.autoid.pose.core.geometry.Pose;
import org.autoid.pose.core.geometry.Side;
import org.autoid.pose.core.geometry.Vec3;
import org.autoid.pose.core.vision.Polarity;
import org.autoid.pose.core.vision.image.RgbU8;

import java.util.ArrayList;
import java.util.List;
import java.util.SplittableRandom;

/**
 * Renders a {@link SceneSpec} by ray casting: every sample at distorted pixel (u, v) is undistorted
 * (inverse of geometry.md's one-term lens), cast from the optical centre, and intersected with the
 * box (slab test in the box frame, nearest face) and the table plane z = 0. Each face shows its
 * side's marker per marker.md. Pure: no files, no threads, no AWT; deterministic for a given spec.
 *
 * <p>Antialiasing is adaptive: one sample at each pixel centre (i + 0.5, j + 0.5); a pixel whose
 * surface/colour class differs from any of its 8 neighbours is re-integrated with s × s stratified
 * samples over its square [i, i+1) × [j, j+1). With 8 neighbours every straight edge crossing a
 * pixel is caught (some neighbour centre lies beyond any line within √2/2 of the pixel centre).
 */
public final class SceneRenderer {
    private SceneRenderer() {}

    /** Light direction for the Lambert-like shading of the faces (from above, a little off-axis). */
    private static final Vec3 LIGHT_DIR = new Vec3(-0.35, 0.25, 1).normalize();
    private static final double AMBIENT = 0.45, DIFFUSE = 0.55;

    public static RenderedScene render(SceneSpec spec) {
        Job job = new Job(spec);
        RgbU8 img = job.run();
        return new RenderedScene(img, spec.boxVisible() ? groundTruth(spec) : null, spec);
    }

    /**
     * Renders the spec's scene with more boxes on the table (each with its own dimensions, module and
     * pose; the spec's own box too when visible) and hands held over it (flat, opaque, skin-coloured).
     * The image has no ground truth of its own: take each box's with {@link #groundTruth} of a spec
     * holding that box alone.
     */
    public static RgbU8 renderSeveral(SceneSpec spec, List<Placed> boxes, List<TableScript.Hand> hands) {
        return new Job(spec, boxes, hands).run();
    }

    /** Which side's face is seen at each pixel centre (i + 0.5, j + 0.5), row-major: the side number
     * 1..6, or 0 for the table or nothing. A segmentation ground truth (e.g. to count how much of
     * a foreshortened side face is visible); costs one sample per pixel.
     */
    public static byte[] sideMap(SceneSpec spec) {
        Job job = new Job(spec);
        int w = job.w, h = job.h;
        byte[] out = new byte[w * h];
        for (int j = 0, i = 0; j < h; j++)
            for (int x = 0; x < w; x++, i++) {
                int key = job.sampleNormalized(job.rays.xn[i], job.rays.yn[i]);
                out[i] = (byte) (key >= 16 && key < 64 ? (key - 16) / 4 + 1 : 0);
            }
        return out;
    }

    /** The ground truth alone (cheap: a few projections), or null when the spec has no box. */
    public static GroundTruth groundTruth(SceneSpec spec) {
        if (!spec.boxVisible()) return null;
        ExactCamera cam = new ExactCamera(spec.camera());
        Pose pose = spec.pose();
        BoxDimensions box = spec.box();
        Side side = pose.sideUp();
        double u = box.module();
        double half = side.verticalExtent(box) / 2;
        Vec3 n = side.normal, a = side.markerAxis, b = side.markerYAxis();
        java.util.function.BiFunction<Double, Double, ImagePoint> proj = (mx, my) -> {
            Vec3 pBox = n.times(half).plus(a.times(mx * u)).plus(b.times(my * u));
            double[] px = cam.project(pose.toWorld(pBox));
            return px == null ? null : new ImagePoint(px[0], px[1]);
        };
        ImagePoint c = proj.apply(0.0, 0.0);
        if (c == null) throw new IllegalArgumentException("the up marker's centre is behind the camera");
        // A small step along the marker's x axis: the tangent of the (distorted) image of the axis.
        ImagePoint c2 = proj.apply(0.01, 0.0);
        double ang = Math.toDegrees(Math.atan2(-(c2.v() - c.v()), c2.u() - c.u()));
        ang = Pose.normalizeDeg(ang);
        double[][] cs = {{-3.5, -1.5}, {3.5, -1.5}, {3.5, 1.5}, {-3.5, 1.5}};
        List<ImagePoint> corners = new ArrayList<>(4);
        for (double[] q : cs) corners.add(proj.apply(q[0], q[1]));
        List<ImagePoint> cells = new ArrayList<>(5);
        for (int i = 0; i < 5; i++) cells.add(proj.apply(-2.0 + i, 0.0));
        boolean inFrame = true;
        int w = spec.camera().width(), h = spec.camera().height();
        // The lens bends straight edges, so check points along every edge, not just the corners.
        for (int e = 0; e < 4 && inFrame; e++) {
            double[] p0 = cs[e], p1 = cs[(e + 1) % 4];
            for (int s = 0; s <= 16; s++) {
                double t = s / 16.0;
                ImagePoint p = proj.apply(p0[0] + t * (p1[0] - p0[0]), p0[1] + t * (p1[1] - p0[1]));
                if (p == null || !p.inside(w, h)) { inFrame = false; break; }
            }
        }
        for (ImagePoint p : corners) if (p == null) inFrame = false;
        double modulePx = Double.NaN;
        if (corners.stream().allMatch(java.util.Objects::nonNull))
            modulePx = (corners.get(0).distance(corners.get(1)) + corners.get(3).distance(corners.get(2))) / 2 / 7;
        return new GroundTruth(pose, side.number, side.opposite().number, c, ang, corners, cells,
                MarkerPattern.bits(side), modulePx, inFrame);
    }

    /** Shading factor of a surface with world normal {@code nw}, relative to a horizontal surface (the table and the top face: 1). */
    static double shade(Vec3 nw) {
        double lam = Math.max(0, nw.dot(LIGHT_DIR));
        return (AMBIENT + DIFFUSE * lam) / (AMBIENT + DIFFUSE * LIGHT_DIR.z());
    }

    /** A box in a scene of several: its dimensions (and module) and its pose. */
    public record Placed(BoxDimensions box, Pose pose) {}

    /** One render: all state in flat primitives so that the per-sample loop allocates nothing. */
    private static final class Job {
        final SceneSpec spec;
        final int w, h;
        // camera (geometry.md, exact model)
        final double cx, cy, fx, fy, k, camZ;
        final double rx, ry, rz, dx, dy, dz, fxv, fyv, fzv;
        // the boxes (the spec's own first, when visible), and hands held over the table
        final Part[] parts;
        final double[][] hands; // x, y, cos, sin, half length, half width, height
        final float[] handCol = {196, 150, 120};
        final float[] tableCol;
        // clutter on the table
        final Item[] items;
        final SplittableRandom noiseRng;
        final RayTable rays;
        // current sample's colour
        float sr, sg, sb;

        Job(SceneSpec spec) {
            this(spec, List.of(), List.of());
        }

        Job(SceneSpec spec, List<Placed> extra, List<TableScript.Hand> handList) {
            this.spec = spec;
            CameraParams p = spec.camera();
            w = p.width(); h = p.height();
            ExactCamera cam = new ExactCamera(p);
            cx = p.cx(); cy = p.cy(); fx = p.fx(); fy = p.fy(); k = p.lensK(); camZ = p.heightM();
            Vec3 r = cam.right(), d = cam.down(), f = cam.axis();
            rx = r.x(); ry = r.y(); rz = r.z(); dx = d.x(); dy = d.y(); dz = d.z(); fxv = f.x(); fyv = f.y(); fzv = f.z();
            SceneSpec.Colours col = spec.colours();
            tableCol = rgb(col.tableRgb());
            List<Part> ps = new ArrayList<>();
            if (spec.boxVisible()) ps.add(new Part(spec, cam, spec.box(), spec.pose()));
            // issue 12's second box in view (its own module), then issue 13's placed boxes
            SceneSpec.SecondBox sb2 = spec.secondBox();
            if (sb2.active()) ps.add(new Part(spec, cam, sb2.box(), sb2.pose()));
            for (Placed pl : extra) ps.add(new Part(spec, cam, pl.box(), pl.pose()));
            parts = ps.toArray(new Part[0]);
            hands = new double[handList.size()][];
            for (int i = 0; i < hands.length; i++) {
                TableScript.Hand hd = handList.get(i);
                double a = Math.toRadians(hd.yawDeg());
                hands[i] = new double[] {hd.x(), hd.y(), Math.cos(a), Math.sin(a), hd.lengthM() / 2, hd.widthM() / 2, hd.heightM()};
            }
            rays = RayTable.of(new RayTable.Key(w, h, cx, cy, fx, fy, k));
            // One root per frame: clutter and noise get independent streams, both fixed by the seed.
            SplittableRandom root = new SplittableRandom(spec.seed());
            SplittableRandom clutterRng = root.split();
            noiseRng = root.split();
            items = spec.clutter().any() ? Clutter.generate(spec, cam, clutterRng) : new Item[0];
        }

        static float[] rgb(int c) { return new float[] {(c >> 16) & 0xFF, (c >> 8) & 0xFF, c & 0xFF}; }
        static float[] grey(int g) { return new float[] {g, g, g}; }
        static float[] scaled(float[] c, float s) { return new float[] {c[0] * s, c[1] * s, c[2] * s}; }

        /**
         * Casts the ray through distorted pixel (u, v); sets (sr, sg, sb) and returns a key naming the
         * surface and colour class hit, so that neighbouring pixels with different keys get supersampled.
         */
        int sample(double u, double v) {
            double xn = (u - cx) / fx, yn = (v - cy) / fy;
            if (k != 0) {
                double s = ExactCamera.undistortScale(Math.sqrt(xn * xn + yn * yn), k);
                xn *= s;
                yn *= s;
            }
            return sampleNormalized(xn, yn);
        }

        /**
         * As {@link #sample}, for an already undistorted normalized image point (x, y). Keys: 16 + face·4 +
         * class for the first box (what {@link #sideMap} reads), 1000 + box·24 + face·4 + class for the others,
         * 900 + i for hand i, 64 + ... for clutter, 1 for the table.
         */
        int sampleNormalized(double xn, double yn) {
            double wx = rx * xn + dx * yn + fxv, wy = ry * xn + dy * yn + fyv, wz = rz * xn + dz * yn + fzv;
            if (wz < 0) {
                for (int i = 0; i < hands.length; i++) {
                    double[] hd = hands[i];
                    double t = (hd[6] - camZ) / wz;
                    double ddx = t * wx - hd[0], ddy = t * wy - hd[1];
                    double lx = ddx * hd[2] + ddy * hd[3], ly = -ddx * hd[3] + ddy * hd[2];
                    if (Math.abs(lx) <= hd[4] && Math.abs(ly) <= hd[5]) {
                        sr = handCol[0]; sg = handCol[1]; sb = handCol[2];
                        return 900 + i;
                    }
                }
            }
            double best = Double.POSITIVE_INFINITY;
            int bestPart = -1, bestFace = -1;
            for (int b = 0; b < parts.length; b++) {
                Part pt = parts[b];
                if (xn < pt.bxMin || xn > pt.bxMax || yn < pt.byMin || yn > pt.byMax) continue;
                double tn = pt.hit(wx, wy, wz);
                if (pt.face >= 0 && tn < best) { best = tn; bestPart = b; bestFace = pt.face; }
            }
            if (bestPart >= 0) {
                Part pt = parts[bestPart];
                int face = bestFace;
                double[] m = pt.m;
                double bx = m[0] * wx + m[3] * wy + m[6] * wz;
                double by = m[1] * wx + m[4] * wy + m[7] * wz;
                double bz = m[2] * wx + m[5] * wy + m[8] * wz;
                double px = pt.ox + best * bx, py = pt.oy + best * by, pz = pt.oz + best * bz;
                double[] a = pt.fa[face], b = pt.fb[face];
                // The face centre lies on the normal, so in-face coordinates are plain dot products.
                double mx = (px * a[0] + py * a[1] + pz * a[2]) * pt.invModule;
                double my = (px * b[0] + py * b[1] + pz * b[2]) * pt.invModule;
                int cls = MarkerPattern.classify(mx, my, pt.code[face]);
                float[] c = pt.faceCol[face * 3 + cls];
                sr = c[0]; sg = c[1]; sb = c[2];
                return bestPart == 0 && spec.boxVisible() ? 16 + face * 4 + cls : 1000 + bestPart * 24 + face * 4 + cls;
            }
            if (wz < 0) {
                double t = -camZ / wz;
                double tx = t * wx, ty = t * wy;
                for (int i = items.length - 1; i >= 0; i--) {
                    Item it = items[i];
                    int hit = it.hit(tx, ty);
                    if (hit > 0) {
                        float[] c = hit == 1 ? it.fg : it.bg;
                        sr = c[0]; sg = c[1]; sb = c[2];
                        return 64 + i * 4 + hit;
                    }
                }
                sr = tableCol[0]; sg = tableCol[1]; sb = tableCol[2];
                return 1;
            }
            sr = sg = sb = 0; // above the horizon: nothing
            return 0;
        }

        RgbU8 run() {
            int n = w * h;
            float[] img = new float[n * 3];
            int[] key = new int[n];
            double[] xs = rays.xn, ys = rays.yn;
            for (int i = 0; i < n; i++) {
                key[i] = sampleNormalized(xs[i], ys[i]);
                img[3 * i] = sr; img[3 * i + 1] = sg; img[3 * i + 2] = sb;
            }
            int s = spec.supersampling();
            if (s > 1) {
                float inv = 1f / (s * s);
                for (int j = 0; j < h; j++) {
                    for (int x = 0; x < w; x++) {
                        int i = j * w + x, kc = key[i];
                        boolean edge = false;
                        for (int ddy = -1; ddy <= 1 && !edge; ddy++) {
                            int jj = j + ddy;
                            if (jj < 0 || jj >= h) continue;
                            for (int ddx = -1; ddx <= 1; ddx++) {
                                int xx = x + ddx;
                                if (xx < 0 || xx >= w) continue;
                                if (key[jj * w + xx] != kc) { edge = true; break; }
                            }
                        }
                        if (!edge) continue;
                        float ar = 0, ag = 0, ab = 0;
                        for (int sy = 0; sy < s; sy++) {
                            double v = j + (sy + 0.5) / s;
                            for (int sx = 0; sx < s; sx++) {
                                sample(x + (sx + 0.5) / s, v);
                                ar += sr; ag += sg; ab += sb;
                            }
                        }
                        img[3 * i] = ar * inv; img[3 * i + 1] = ag * inv; img[3 * i + 2] = ab * inv;
                    }
                }
            }
            Effects.hand(img, w, h, spec.hand());
            Effects.illumination(img, w, h, spec);
            Effects.highlight(img, w, h, spec.highlight());
            if (spec.blurSigma() > 0) Effects.gaussianBlur(img, w, h, spec.blurSigma());
            if (spec.motion().active()) img = Effects.motionBlur(img, w, h, spec.motion());
            return Effects.finish(img, w, h, spec.gain(), spec.noiseSigma(), noiseRng);
        }
    }

    /** One box of a render: rotation box→world (row-major), half extents, camera centre in the box frame, faces. */
    private static final class Part {
        final double[] m = new double[9];
        final double hx, hy, hz, ox, oy, oz, invModule;
        // per face (index = side number - 1): marker axes in the box frame, cell code, colours by class
        final double[][] fa = new double[6][3], fb = new double[6][3];
        final int[] code = new int[6];
        final float[][] faceCol = new float[6 * 3][]; // [face*3 + class] → rgb
        // The box's image in undistorted normalized coordinates lies inside the bounding box of its
        // projected corners (a perspective image of a convex body is the hull of its corners' images):
        // rays outside it skip the slab test.
        double bxMin = Double.POSITIVE_INFINITY, bxMax = Double.NEGATIVE_INFINITY, byMin = Double.POSITIVE_INFINITY, byMax = Double.NEGATIVE_INFINITY;
        int face; // the face of the last hit, -1 for a miss

        Part(SceneSpec spec, ExactCamera cam, BoxDimensions bd, Pose pose) {
            hx = bd.length() / 2; hy = bd.width() / 2; hz = bd.height() / 2;
            invModule = 1 / bd.module();
            double camZ = spec.camera().heightM();
            for (int i = 0; i < 3; i++) for (int j = 0; j < 3; j++) m[i * 3 + j] = pose.rotation().get(i, j);
            Vec3 q = new Vec3(0, 0, camZ).minus(pose.centre());
            // Rᵀ·q: the camera centre in the box frame.
            ox = m[0] * q.x() + m[3] * q.y() + m[6] * q.z();
            oy = m[1] * q.x() + m[4] * q.y() + m[7] * q.z();
            oz = m[2] * q.x() + m[5] * q.y() + m[8] * q.z();
            SceneSpec.Colours col = spec.colours();
            float[] faceRgb = Job.rgb(col.faceRgb());
            float[] light = Job.grey(col.markerLight()), dark = Job.grey(col.markerDark());
            boolean inverted = spec.polarity() == Polarity.DARK;
            for (Side s : Side.values()) {
                int fi = s.number - 1;
                Vec3 a = s.markerAxis, b = s.markerYAxis();
                fa[fi] = new double[] {a.x(), a.y(), a.z()};
                fb[fi] = new double[] {b.x(), b.y(), b.z()};
                code[fi] = MarkerPattern.code(s.number);
                float sh = (float) shade(pose.rotation().apply(s.normal));
                // LIGHT: light print on the dark face. DARK (marker.md "Polarity"): a light label covers
                // the face (so the quiet zone is light) and the marker's light and dark swap.
                float[] outside = inverted ? light : faceRgb, lit = inverted ? dark : light, unlit = inverted ? light : dark;
                faceCol[fi * 3 + MarkerPattern.OUTSIDE] = Job.scaled(outside, sh);
                faceCol[fi * 3 + MarkerPattern.LIGHT] = Job.scaled(lit, sh);
                faceCol[fi * 3 + MarkerPattern.DARK] = Job.scaled(unlit, sh);
            }
            boolean allInFront = true;
            for (int sx = -1; sx <= 1; sx += 2)
                for (int sy = -1; sy <= 1; sy += 2)
                    for (int sz = -1; sz <= 1; sz += 2) {
                        Vec3 q2 = cam.toCamera(pose.toWorld(new Vec3(sx * hx, sy * hy, sz * hz)));
                        if (q2.z() <= 1e-9) { allInFront = false; continue; }
                        double qx = q2.x() / q2.z(), qy = q2.y() / q2.z();
                        bxMin = Math.min(bxMin, qx); bxMax = Math.max(bxMax, qx);
                        byMin = Math.min(byMin, qy); byMax = Math.max(byMax, qy);
                    }
            if (!allInFront) { // part of the box behind the camera: no culling
                bxMin = byMin = Double.NEGATIVE_INFINITY; bxMax = byMax = Double.POSITIVE_INFINITY;
            } else { // a hair of slack for rounding
                bxMin -= 1e-9; byMin -= 1e-9; bxMax += 1e-9; byMax += 1e-9;
            }
        }

        /** Slab test of the world ray (wx, wy, wz) from the camera: the entry distance; sets {@link #face} (-1: miss). */
        double hit(double wx, double wy, double wz) {
            double bx = m[0] * wx + m[3] * wy + m[6] * wz;
            double by = m[1] * wx + m[4] * wy + m[7] * wz;
            double bz = m[2] * wx + m[5] * wy + m[8] * wz;
            // Slab test: entry = the largest of the per-axis near distances; its axis and sign name the face.
            double tNear = Double.NEGATIVE_INFINITY, tFar = Double.POSITIVE_INFINITY;
            face = -1;
            // x slab → sides 5 (−x) / 6 (+x)
            if (Math.abs(bx) < 1e-15) { if (Math.abs(ox) > hx) return Double.NaN; }
            else {
                double t1 = (-hx - ox) / bx, t2 = (hx - ox) / bx;
                double tn = Math.min(t1, t2), tf = Math.max(t1, t2);
                if (tn > tNear) { tNear = tn; face = bx < 0 ? 5 : 4; }
                if (tf < tFar) tFar = tf;
            }
            // y slab → sides 3 (−y) / 4 (+y)
            if (Math.abs(by) < 1e-15) { if (Math.abs(oy) > hy) { face = -1; return Double.NaN; } }
            else {
                double t1 = (-hy - oy) / by, t2 = (hy - oy) / by;
                double tn = Math.min(t1, t2), tf = Math.max(t1, t2);
                if (tn > tNear) { tNear = tn; face = by < 0 ? 3 : 2; }
                if (tf < tFar) tFar = tf;
            }
            // z slab → sides 1 (+z) / 2 (−z)
            if (Math.abs(bz) < 1e-15) { if (Math.abs(oz) > hz) { face = -1; return Double.NaN; } }
            else {
                double t1 = (-hz - oz) / bz, t2 = (hz - oz) / bz;
                double tn = Math.min(t1, t2), tf = Math.max(t1, t2);
                if (tn > tNear) { tNear = tn; face = bz < 0 ? 0 : 1; }
                if (tf < tFar) tFar = tf;
            }
            if (face < 0 || !(tNear <= tFar) || !(tNear > 0)) { face = -1; return Double.NaN; }
            return tNear;
        }
    }

    /**
     * A flat thing lying on the table: an oriented rectangle, optionally patterned by a bitmap.
     * {@link #hit} returns 0 (not here), 1 (foreground colour) or 2 (background colour).
     */
    static final class Item {
        final double x, y, cos, sin, hw, hh, rad2;
        final boolean[] bitmap; // row-major, nx × ny; null = solid
        final int nx, ny;
        final float[] fg, bg;   // bg null = transparent where the bitmap is off

        Item(double x, double y, double angle, double hw, double hh, boolean[] bitmap, int nx, int ny, float[] fg, float[] bg) {
            this.x = x; this.y = y; this.cos = Math.cos(angle); this.sin = Math.sin(angle); this.hw = hw; this.hh = hh;
            this.rad2 = hw * hw + hh * hh; this.bitmap = bitmap; this.nx = nx; this.ny = ny; this.fg = fg; this.bg = bg;
        }

        int hit(double px, double py) {
            double ddx = px - x, ddy = py - y;
            if (ddx * ddx + ddy * ddy > rad2) return 0;
            double lx = ddx * cos + ddy * sin, ly = -ddx * sin + ddy * cos;
            if (Math.abs(lx) > hw || Math.abs(ly) > hh) return 0;
            if (bitmap == null) return 1;
            int ix = (int) ((lx + hw) / (2 * hw) * nx), iy = (int) ((ly + hh) / (2 * hh) * ny);
            if (ix >= nx) ix = nx - 1;
            if (iy >= ny) iy = ny - 1;
            if (bitmap[iy * nx + ix]) return 1;
            return bg != null ? 2 : 0;
        }
    }
}

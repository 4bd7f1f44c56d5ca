package org.autoid.pose.core.sim;

import org.autoid.pose.core.geometry.ExactCamera;
import org.autoid.pose.core.geometry.Vec3;

import java.util.ArrayList;
import java.util.List;
import java.util.SplittableRandom;

/**
 * Generates the table clutter of {@link SceneSpec.Clutter}: things that look a bit like markers
 * but are not (marker.md): solid light bars read 11111 (stop cell light, code 111: rejected) and
 * glyph strokes are a fraction of a module wide, so they never form 1u cells.
 */
final class Clutter {
    private Clutter() {}

    static SceneRenderer.Item[] generate(SceneSpec spec, ExactCamera cam, SplittableRandom rng) {
        int w = spec.camera().width(), h = spec.camera().height();
        // The table area seen: bounding box of the image border's footprint on z = 0.
        double x0 = Double.MAX_VALUE, x1 = -Double.MAX_VALUE, y0 = Double.MAX_VALUE, y1 = -Double.MAX_VALUE;
        for (int i = 0; i <= 4; i++) {
            for (double[] uv : new double[][] {{w * i / 4.0, 0}, {w * i / 4.0, h}, {0, h * i / 4.0}, {w, h * i / 4.0}}) {
                Vec3 p = cam.pixelToPlane(uv[0], uv[1], 0);
                if (p == null) continue;
                x0 = Math.min(x0, p.x()); x1 = Math.max(x1, p.x()); y0 = Math.min(y0, p.y()); y1 = Math.max(y1, p.y());
            }
        }
        if (x0 > x1) return new SceneRenderer.Item[0];
        double u = spec.box().module();
        float light = spec.colours().markerLight();
        float[] lightCol = {light, light, light};
        SceneSpec.Clutter c = spec.clutter();
        List<SceneRenderer.Item> out = new ArrayList<>();
        for (int i = 0; i < c.rectangles(); i++) {
            double a = rng.nextDouble(0.01, 0.08), b = rng.nextDouble(0.01, 0.08);
            int g = rng.nextInt(30, 221);
            // Muted colours: a grey with a small random tint.
            float[] col = {clamp(g + rng.nextInt(-25, 26)), clamp(g + rng.nextInt(-25, 26)), clamp(g + rng.nextInt(-25, 26))};
            out.add(new SceneRenderer.Item(rng.nextDouble(x0, x1), rng.nextDouble(y0, y1), rng.nextDouble(0, 2 * Math.PI),
                    a / 2, b / 2, null, 0, 0, col, null));
        }
        for (int i = 0; i < c.lightBars(); i++) {
            double s = rng.nextDouble(0.6, 1.5);
            double len = 7 * u * s * rng.nextDouble(0.8, 1.25), wid = 3 * u * s * rng.nextDouble(0.8, 1.25);
            out.add(new SceneRenderer.Item(rng.nextDouble(x0, x1), rng.nextDouble(y0, y1), rng.nextDouble(0, 2 * Math.PI),
                    len / 2, wid / 2, null, 0, 0, lightCol, null));
        }
        for (int i = 0; i < c.textBlocks(); i++) {
            int chars = rng.nextInt(3, 11), lines = rng.nextInt(1, 4);
            int pad = 2, nx = chars * 6 - 1 + 2 * pad, ny = lines * 9 - 2 + 2 * pad;
            boolean[] bm = new boolean[nx * ny];
            for (int l = 0; l < lines; l++)
                for (int ch = 0; ch < chars; ch++) glyph(bm, nx, pad + ch * 6, pad + l * 9, rng);
            double pitch = u * rng.nextDouble(0.15, 0.3); // stroke width: a fraction of a module
            boolean onPaper = rng.nextBoolean();
            float[] fg = onPaper ? new float[] {25, 25, 30} : lightCol;
            float[] bg = onPaper ? new float[] {light * 0.95f, light * 0.95f, light * 0.9f} : null;
            out.add(new SceneRenderer.Item(rng.nextDouble(x0, x1), rng.nextDouble(y0, y1), rng.nextDouble(0, 2 * Math.PI),
                    nx * pitch / 2, ny * pitch / 2, bm, nx, ny, fg, bg));
        }
        return out.toArray(new SceneRenderer.Item[0]);
    }

    private static float clamp(int v) { return Math.max(0, Math.min(255, v)); }

    /** A 5 × 7 seven-segment-like glyph at (gx, gy): each stroke present with probability 1/2, at least two. */
    private static void glyph(boolean[] bm, int nx, int gx, int gy, SplittableRandom rng) {
        int[][] segs = {{0, 0, 4, 0}, {0, 3, 4, 3}, {0, 6, 4, 6}, {0, 0, 0, 3}, {0, 3, 0, 6}, {4, 0, 4, 3}, {4, 3, 4, 6}, {2, 0, 2, 6}};
        int drawn = 0;
        for (int[] s : segs) {
            if (rng.nextBoolean() || (drawn < 2 && s == segs[segs.length - 1])) {
                drawn++;
                for (int y = s[1]; y <= s[3]; y++) for (int x = s[0]; x <= s[2]; x++) bm[(gy + y) * nx + gx + x] = true;
            }
        }
    }
}

package org.autoid.pose.core.sim;

import org.autoid.pose.core.vision.image.RgbU8;

import java.util.SplittableRandom;

/** Image-space degradations on the linear float frame (interleaved RGB, 0..255 scale), then quantization. */
final class Effects {
    private Effects() {}

    /** Lighting gradient, shadow band and vignetting: per-pixel multiplicative illumination. */
    static void illumination(float[] img, int w, int h, SceneSpec spec) {
        SceneSpec.Gradient g = spec.gradient();
        SceneSpec.ShadowBand sh = spec.shadow();
        double vig = spec.vignetting(), corner2 = (w * w + h * h) / 4.0;
        boolean grad = g.strength() != 0, shadow = sh.active(), vignette = vig > 0;
        if (!grad && !shadow && !vignette) return;
        double ga = Math.toRadians(g.angleDeg());
        // Screen counter-clockwise: +v is down, so the direction's v component is −sin.
        double gu = Math.cos(ga), gv = -Math.sin(ga), halfDiag = 0.5 * Math.hypot(w, h);
        double sa = Math.toRadians(sh.angleDeg());
        double nu = Math.sin(sa), nv = Math.cos(sa); // normal of the band's centre line (u, v) + t (cos, −sin)
        double half = sh.widthPx() / 2;
        for (int j = 0; j < h; j++) {
            double v = j + 0.5;
            for (int x = 0; x < w; x++) {
                double u = x + 0.5, f = 1;
                if (grad) f *= 1 + g.strength() * ((u - w / 2.0) * gu + (v - h / 2.0) * gv) / halfDiag;
                if (shadow) {
                    double dist = Math.abs((u - sh.u()) * nu + (v - sh.v()) * nv);
                    // Coverage of the pixel by the band, antialiased over one pixel.
                    double cov = Math.max(0, Math.min(1, half - dist + 0.5));
                    f *= 1 - sh.darkness() * cov;
                }
                if (vignette) {
                    double du = u - w / 2.0, dv = v - h / 2.0;
                    f *= 1 - vig * (du * du + dv * dv) / corner2;
                }
                int i = 3 * (j * w + x);
                img[i] *= f; img[i + 1] *= f; img[i + 2] *= f;
            }
        }
    }

    /**
     * The specular highlight: light added on top of what the surfaces reflect (a lamp mirrored by a
     * glossy carton), so it can go past white; {@link #finish} clips it at 255 like a sensor.
     */
    static void highlight(float[] img, int w, int h, SceneSpec.Highlight hl) {
        if (!hl.active()) return;
        // Out to where the added light falls below 1/8 of a grey level.
        double reach = hl.sigmaMajorPx() * Math.sqrt(2 * Math.log(Math.max(1.0001, 8 * hl.peak())));
        int x0 = Math.max(0, (int) (hl.u() - reach)), x1 = Math.min(w - 1, (int) (hl.u() + reach) + 1);
        int y0 = Math.max(0, (int) (hl.v() - reach)), y1 = Math.min(h - 1, (int) (hl.v() + reach) + 1);
        for (int y = y0; y <= y1; y++)
            for (int x = x0; x <= x1; x++) {
                float add = (float) hl.at(x + 0.5, y + 0.5);
                int i = 3 * (y * w + x);
                img[i] += add; img[i + 1] += add; img[i + 2] += add;
            }
    }

    /**
     * The hand-like occluder, composited over the frame: a forearm, a palm, four fingers and a thumb
     * as round-ended strokes (capsules); a pixel's coverage is clamp(½ − signed distance), which
     * antialiases the outline over one pixel.
     */
    static void hand(float[] img, int w, int h, SceneSpec.Hand hand) {
        if (!hand.active()) return;
        double[] caps = handCapsules(hand);
        double reach = 0;
        for (int c = 0; c < caps.length; c += 5)
            reach = Math.max(reach, Math.max(Math.hypot(caps[c] - hand.u(), caps[c + 1] - hand.v()), Math.hypot(caps[c + 2] - hand.u(), caps[c + 3] - hand.v())) + caps[c + 4]);
        int x0 = Math.max(0, (int) (hand.u() - reach)), x1 = Math.min(w - 1, (int) (hand.u() + reach) + 1);
        int y0 = Math.max(0, (int) (hand.v() - reach)), y1 = Math.min(h - 1, (int) (hand.v() + reach) + 1);
        float r = (hand.rgb() >> 16) & 0xFF, g = (hand.rgb() >> 8) & 0xFF, b = hand.rgb() & 0xFF;
        for (int y = y0; y <= y1; y++)
            for (int x = x0; x <= x1; x++) {
                double cov = Math.max(0, Math.min(1, 0.5 - signedDistance(caps, x + 0.5, y + 0.5)));
                if (cov <= 0) continue;
                float a = (float) cov;
                int i = 3 * (y * w + x);
                img[i] += a * (r - img[i]); img[i + 1] += a * (g - img[i + 1]); img[i + 2] += a * (b - img[i + 2]);
            }
    }

    /** Whether image point (u, v) is (at least partly) covered by the hand. */
    static boolean handCovers(SceneSpec.Hand hand, double u, double v) {
        return hand.active() && signedDistance(handCapsules(hand), u, v) < 0.5;
    }

    /** The hand's strokes as {x0, y0, x1, y1, radius} quintuples in image pixels. */
    static double[] handCapsules(SceneSpec.Hand hand) {
        double p = hand.palmPx(), a = Math.toRadians(hand.angleDeg());
        double ca = Math.cos(a), sa = -Math.sin(a); // screen counter-clockwise, v down
        // Local frame: x toward the finger tips, y across; units of the palm's width.
        double[][] local = {
                {-3.2, 0, -0.25, 0, 0.33},        // forearm, from outside the palm
                {-0.2, 0, 0.2, 0, 0.42},          // palm
                {0.5, -0.3, 1.05, -0.36, 0.09},   // fingers
                {0.55, -0.1, 1.25, -0.12, 0.095},
                {0.55, 0.1, 1.2, 0.12, 0.095},
                {0.5, 0.3, 0.95, 0.38, 0.085},
                {0.05, 0.42, 0.45, 0.75, 0.11}};  // thumb
        double[] out = new double[local.length * 5];
        for (int i = 0; i < local.length; i++) {
            double[] l = local[i];
            out[5 * i] = hand.u() + p * (l[0] * ca - l[1] * sa);
            out[5 * i + 1] = hand.v() + p * (l[0] * sa + l[1] * ca);
            out[5 * i + 2] = hand.u() + p * (l[2] * ca - l[3] * sa);
            out[5 * i + 3] = hand.v() + p * (l[2] * sa + l[3] * ca);
            out[5 * i + 4] = p * l[4];
        }
        return out;
    }

    private static double signedDistance(double[] caps, double u, double v) {
        double best = Double.POSITIVE_INFINITY;
        for (int c = 0; c < caps.length; c += 5) {
            double ax = caps[c], ay = caps[c + 1], bx = caps[c + 2] - ax, by = caps[c + 3] - ay;
            double t = ((u - ax) * bx + (v - ay) * by) / (bx * bx + by * by);
            t = t < 0 ? 0 : t > 1 ? 1 : t;
            double d = Math.hypot(u - ax - t * bx, v - ay - t * by) - caps[c + 4];
            if (d < best) best = d;
        }
        return best;
    }

    /** Separable Gaussian blur with clamped borders, radius ⌈3σ⌉; the interior runs without border tests. */
    static void gaussianBlur(float[] img, int w, int h, double sigma) {
        int r = (int) Math.ceil(3 * sigma);
        if (r < 1) return;
        float[] kern = new float[2 * r + 1];
        double sum = 0;
        for (int i = -r; i <= r; i++) sum += kern[i + r] = (float) Math.exp(-i * i / (2 * sigma * sigma));
        for (int i = 0; i < kern.length; i++) kern[i] /= (float) sum;
        float[] tmp = new float[img.length];
        int rs = 3 * w; // floats per row
        // Horizontal: channels are interleaved, so a neighbour t pixels away is 3t floats away; the
        // interior of a row is one flat loop, only r pixels at each end need clamping.
        for (int y = 0; y < h; y++) {
            int row = y * rs;
            for (int x = 0; x < w; x++) {
                if (x == r && w - r > r) {
                    int end = row + 3 * (w - r);
                    for (int i = row + 3 * r; i < end; i++) {
                        float acc = 0;
                        for (int t = 0, p = i - 3 * r; t <= 2 * r; t++, p += 3) acc += kern[t] * img[p];
                        tmp[i] = acc;
                    }
                    x = w - r - 1;
                    continue;
                }
                for (int c = 0; c < 3; c++) {
                    float acc = 0;
                    for (int t = -r; t <= r; t++) {
                        int xx = x + t; xx = xx < 0 ? 0 : xx >= w ? w - 1 : xx;
                        acc += kern[t + r] * img[row + 3 * xx + c];
                    }
                    tmp[row + 3 * x + c] = acc;
                }
            }
        }
        // Vertical: whole rows at a time, so memory is read in order.
        java.util.Arrays.fill(img, 0f);
        for (int y = 0; y < h; y++) {
            int out = y * rs;
            for (int t = -r; t <= r; t++) {
                int yy = y + t; yy = yy < 0 ? 0 : yy >= h ? h - 1 : yy;
                int in = yy * rs;
                float kv = kern[t + r];
                for (int i = 0; i < rs; i++) img[out + i] += kv * tmp[in + i];
            }
        }
    }

    /** Uniform linear motion blur: mean of bilinear samples every ≤ 1 px along a centred segment. */
    static float[] motionBlur(float[] img, int w, int h, SceneSpec.MotionBlur mb) {
        double a = Math.toRadians(mb.angleDeg()), len = mb.lengthPx();
        double du = Math.cos(a), dv = -Math.sin(a);
        int taps = (int) Math.ceil(len) + 1;
        double[] ou = new double[taps], ov = new double[taps];
        for (int t = 0; t < taps; t++) {
            double s = -len / 2 + len * t / (taps - 1);
            ou[t] = s * du; ov[t] = s * dv;
        }
        float inv = 1f / taps;
        float[] out = new float[img.length];
        for (int y = 0; y < h; y++) {
            for (int x = 0; x < w; x++) {
                float a0 = 0, a1 = 0, a2 = 0;
                for (int t = 0; t < taps; t++) {
                    double su = x + ou[t], sv = y + ov[t];
                    su = su < 0 ? 0 : su > w - 1 ? w - 1 : su;
                    sv = sv < 0 ? 0 : sv > h - 1 ? h - 1 : sv;
                    int iu = (int) su, iv = (int) sv;
                    if (iu > w - 2) iu = Math.max(0, w - 2);
                    if (iv > h - 2) iv = Math.max(0, h - 2);
                    float fu = (float) (su - iu), fv = (float) (sv - iv);
                    int iu1 = Math.min(iu + 1, w - 1), iv1 = Math.min(iv + 1, h - 1);
                    int p00 = 3 * (iv * w + iu), p10 = 3 * (iv * w + iu1), p01 = 3 * (iv1 * w + iu), p11 = 3 * (iv1 * w + iu1);
                    float w00 = (1 - fu) * (1 - fv), w10 = fu * (1 - fv), w01 = (1 - fu) * fv, w11 = fu * fv;
                    a0 += w00 * img[p00] + w10 * img[p10] + w01 * img[p01] + w11 * img[p11];
                    a1 += w00 * img[p00 + 1] + w10 * img[p10 + 1] + w01 * img[p01 + 1] + w11 * img[p11 + 1];
                    a2 += w00 * img[p00 + 2] + w10 * img[p10 + 2] + w01 * img[p01 + 2] + w11 * img[p11 + 2];
                }
                int o = 3 * (y * w + x);
                out[o] = a0 * inv; out[o + 1] = a1 * inv; out[o + 2] = a2 * inv;
            }
        }
        return out;
    }

    /**
     * Standard normal quantiles at (i + 0.5) / 2¹⁶: indexed by 16 random bits they are a Gaussian
     * sample (tails cut at ±4.3σ, irrelevant for sensor noise) at a fraction of the cost of
     * {@code nextGaussian}, four per {@code nextLong}.
     */
    private static final float[] GAUSS = new float[1 << 16];
    static {
        for (int i = 0; i < GAUSS.length; i++) GAUSS[i] = (float) inverseNormal((i + 0.5) / GAUSS.length);
    }

    /** Acklam's rational approximation of the standard normal quantile (relative error < 1.2e-9). */
    static double inverseNormal(double p) {
        double[] a = {-3.969683028665376e+01, 2.209460984245205e+02, -2.759285104469687e+02, 1.383577518672690e+02, -3.066479806614716e+01, 2.506628277459239e+00};
        double[] b = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02, 6.680131188771972e+01, -1.328068155288572e+01};
        double[] c = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00, -2.549732539343734e+00, 4.374664141464968e+00, 2.938163982698783e+00};
        double[] d = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00, 3.754408661907416e+00};
        double lo = 0.02425, q, rr;
        if (p < lo) {
            q = Math.sqrt(-2 * Math.log(p));
            return (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) / ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
        }
        if (p > 1 - lo) {
            q = Math.sqrt(-2 * Math.log(1 - p));
            return -(((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) / ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
        }
        q = p - 0.5;
        rr = q * q;
        return (((((a[0] * rr + a[1]) * rr + a[2]) * rr + a[3]) * rr + a[4]) * rr + a[5]) * q
                / (((((b[0] * rr + b[1]) * rr + b[2]) * rr + b[3]) * rr + b[4]) * rr + 1);
    }

    /** Gain, additive Gaussian noise (independent per channel), rounding and clipping to 8 bits. */
    static RgbU8 finish(float[] img, int w, int h, double gain, double sigma, SplittableRandom rng) {
        RgbU8 out = new RgbU8(w, h);
        byte[] d = out.data;
        float g = (float) gain, sg = (float) sigma;
        boolean noise = sigma > 0;
        long bits = 0;
        for (int i = 0; i < img.length; i++) {
            float v = img[i] * g;
            if (noise) {
                if ((i & 3) == 0) bits = rng.nextLong();
                v += sg * GAUSS[(int) (bits >>> (16 * (i & 3))) & 0xFFFF];
            }
            int q = v <= 0 ? 0 : (int) (v + 0.5f);
            d[i] = (byte) (q > 255 ? 255 : q);
        }
        return out;
    }
}

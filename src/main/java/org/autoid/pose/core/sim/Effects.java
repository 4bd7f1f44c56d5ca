package org.autoid.pose.core.sim;

import org.autoid.pose.core.vision.image.RgbU8;

import java.util.SplittableRandom;

/** Image-space degradations on the linear float frame (interleaved RGB, 0..255 scale), then quantization. */
final class Effects {
    private Effects() {}

    /** Lighting gradient and shadow band: per-pixel multiplicative illumination. */
    static void illumination(float[] img, int w, int h, SceneSpec spec) {
        SceneSpec.Gradient g = spec.gradient();
        SceneSpec.ShadowBand sh = spec.shadow();
        boolean grad = g.strength() != 0, shadow = sh.active();
        if (!grad && !shadow) return;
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
                int i = 3 * (j * w + x);
                img[i] *= f; img[i + 1] *= f; img[i + 2] *= f;
            }
        }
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

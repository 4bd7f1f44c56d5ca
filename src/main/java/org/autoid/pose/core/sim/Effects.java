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

    /** Separable Gaussian blur with clamped borders, radius ⌈3σ⌉. */
    static void gaussianBlur(float[] img, int w, int h, double sigma) {
        int r = (int) Math.ceil(3 * sigma);
        if (r < 1) return;
        float[] kern = new float[2 * r + 1];
        double sum = 0;
        for (int i = -r; i <= r; i++) sum += kern[i + r] = (float) Math.exp(-i * i / (2 * sigma * sigma));
        for (int i = 0; i < kern.length; i++) kern[i] /= (float) sum;
        float[] tmp = new float[img.length];
        for (int y = 0; y < h; y++) {
            int row = y * w;
            for (int x = 0; x < w; x++) {
                float a = 0, b = 0, c = 0;
                for (int t = -r; t <= r; t++) {
                    int xx = x + t; xx = xx < 0 ? 0 : xx >= w ? w - 1 : xx;
                    int i = 3 * (row + xx);
                    float kv = kern[t + r];
                    a += kv * img[i]; b += kv * img[i + 1]; c += kv * img[i + 2];
                }
                int o = 3 * (row + x);
                tmp[o] = a; tmp[o + 1] = b; tmp[o + 2] = c;
            }
        }
        for (int y = 0; y < h; y++) {
            for (int x = 0; x < w; x++) {
                float a = 0, b = 0, c = 0;
                for (int t = -r; t <= r; t++) {
                    int yy = y + t; yy = yy < 0 ? 0 : yy >= h ? h - 1 : yy;
                    int i = 3 * (yy * w + x);
                    float kv = kern[t + r];
                    a += kv * tmp[i]; b += kv * tmp[i + 1]; c += kv * tmp[i + 2];
                }
                int o = 3 * (y * w + x);
                img[o] = a; img[o + 1] = b; img[o + 2] = c;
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

    /** Gain, additive Gaussian noise (independent per channel), rounding and clipping to 8 bits. */
    static RgbU8 finish(float[] img, int w, int h, double gain, double sigma, SplittableRandom rng) {
        RgbU8 out = new RgbU8(w, h);
        byte[] d = out.data;
        float g = (float) gain;
        boolean noise = sigma > 0;
        for (int i = 0; i < img.length; i++) {
            double v = img[i] * g;
            if (noise) v += sigma * rng.nextGaussian();
            int q = (int) Math.round(v);
            d[i] = (byte) (q < 0 ? 0 : q > 255 ? 255 : q);
        }
        return out;
    }
}

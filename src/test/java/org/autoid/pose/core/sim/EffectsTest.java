package org.autoid.pose.core.sim;

import org.autoid.pose.core.vision.image.RgbU8;
import org.junit.jupiter.api.Test;

import java.util.SplittableRandom;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

class EffectsTest {
    @Test
    void noiseHasTheRequestedSigmaAndZeroMean() {
        float[] img = new float[3 * 200 * 200];
        java.util.Arrays.fill(img, 128);
        RgbU8 out = Effects.finish(img, 200, 200, 1, 5, new SplittableRandom(9));
        double s = 0, s2 = 0;
        for (byte b : out.data) { int v = (b & 0xFF) - 128; s += v; s2 += v * v; }
        int n = out.data.length;
        assertThat(s / n).isCloseTo(0, within(0.05));
        // Rounding to integers adds 1/12 to the variance.
        assertThat(Math.sqrt(s2 / n - 1.0 / 12)).isCloseTo(5, within(0.05));
    }

    @Test
    void inverseNormalIsTheQuantile() {
        assertThat(Effects.inverseNormal(0.5)).isCloseTo(0, within(1e-9));
        assertThat(Effects.inverseNormal(0.975)).isCloseTo(1.959963985, within(1e-7));
        assertThat(Effects.inverseNormal(0.001)).isCloseTo(-3.090232306, within(1e-7));
    }

    @Test
    void blurPreservesFlatImagesAndTotalLight() {
        int w = 30, h = 20;
        float[] img = new float[3 * w * h];
        java.util.Arrays.fill(img, 77);
        Effects.gaussianBlur(img, w, h, 1.2);
        for (float v : img) assertThat(v).isCloseTo(77f, within(1e-3f));
        float[] dot = new float[3 * w * h];
        dot[3 * (10 * w + 15)] = 1000;
        Effects.gaussianBlur(dot, w, h, 1.0);
        double sum = 0;
        for (int i = 0; i < dot.length; i += 3) sum += dot[i];
        assertThat(sum).isCloseTo(1000, within(0.5));
        assertThat(dot[3 * (10 * w + 14)]).isEqualTo(dot[3 * (10 * w + 16)]);
        assertThat(dot[3 * (9 * w + 15)]).isCloseTo(dot[3 * (10 * w + 14)], within(1e-3f));
    }
}

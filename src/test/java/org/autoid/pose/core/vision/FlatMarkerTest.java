package org.autoid.pose.core.vision;

import org.autoid.pose.core.vision.image.RgbU8;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

/**
 * The detector on markers drawn flat in the image plane (no camera), where the true centre,
 * angle and corners are known exactly. The perspective scenes are in the renderer tests.
 */
class FlatMarkerTest {

    /** Draws marker.md's layout with 8×8 supersampling: centre (cx, cy), module m px, screen angle deg. */
    static RgbU8 draw(int w, int h, double cx, double cy, double m, double deg, int side, boolean light) {
        RgbU8 img = new RgbU8(w, h);
        double t = Math.toRadians(deg), ca = Math.cos(t), sa = Math.sin(t);
        int fg = light ? 230 : 25, bg = light ? 35 : 220;
        int[] cells = {1, (side >> 2) & 1, (side >> 1) & 1, side & 1, 0};
        int ss = 8;
        for (int y = 0; y < h; y++)
            for (int x = 0; x < w; x++) {
                double acc = 0;
                for (int j = 0; j < ss; j++)
                    for (int i = 0; i < ss; i++) {
                        double px = x + (i + 0.5) / ss - cx, py = y + (j + 0.5) / ss - cy;
                        // screen ccw angle: marker x = (ca, -sa) in image, marker y = (-sa, -ca)
                        double mx = (px * ca - py * sa) / m, my = (-px * sa - py * ca) / m;
                        acc += inMarker(mx, my, cells) ? fg : bg;
                    }
                int v = (int) Math.round(acc / (ss * ss));
                img.set(x, y, v, v, v);
            }
        return img;
    }

    static boolean inMarker(double mx, double my, int[] cells) {
        if (Math.abs(mx) > 3.5 || Math.abs(my) > 1.5) return false;
        if (Math.abs(mx) > 2.5 || Math.abs(my) > 0.5) return true;
        int i = (int) Math.floor(mx + 2.5);
        return cells[Math.min(4, Math.max(0, i))] == 1;
    }

    @ParameterizedTest
    @CsvSource({"1,0", "2,37", "3,90", "4,181.5", "5,270", "6,333.3", "1,359"})
    void readsSideCentreAndAngleOverTheFullCircle(int side, double deg) {
        RgbU8 img = draw(320, 240, 161.3, 118.7, 5.0, deg, side, true);
        DetectionResult r = new MarkerDetector().detect(img);
        assertThat(r.markers()).as(r.rejections().toString()).hasSize(1);
        MarkerObservation o = r.markers().get(0);
        assertThat(o.side()).isEqualTo(side);
        // The 8×8 supersampled drawing itself puts edges on a 1/8 px grid: up to 0.06 px off.
        assertThat(o.u()).isCloseTo(161.3, within(0.07));
        assertThat(o.v()).isCloseTo(118.7, within(0.07));
        double err = Math.abs(((o.angleImgDeg() - deg) % 360 + 540) % 360 - 180);
        assertThat(err).isLessThan(0.1);
        assertThat(o.modulePx()).isCloseTo(5.0, within(0.05));
    }

    @Test
    void largeFramesFindSmallMarkersThroughTheFullResolutionFallback() {
        // 3 px modules are 1.5 px in the coarse image: too small there, found at full resolution.
        RgbU8 small = draw(640, 480, 400.4, 300.6, 3.0, 77, 3, true);
        DetectionResult r = new MarkerDetector().detect(small);
        assertThat(r.markers()).hasSize(1);
        assertThat(r.markers().get(0).side()).isEqualTo(3);
        assertThat(r.markers().get(0).u()).isCloseTo(400.4, within(0.1));
        // 9 px modules go through the coarse search and come out as exact as at full resolution.
        RgbU8 big = draw(640, 480, 300.3, 200.2, 9.0, 200, 6, true);
        MarkerObservation o = new MarkerDetector().detect(big).markers().get(0);
        assertThat(o.side()).isEqualTo(6);
        assertThat(o.u()).isCloseTo(300.3, within(0.07));
        assertThat(o.v()).isCloseTo(200.2, within(0.07));
        assertThat(Math.abs(o.angleImgDeg() - 200)).isLessThan(0.1);
    }

    @Test
    void darkMarkerOnLightLabel() {
        RgbU8 img = draw(320, 240, 100.2, 140.9, 4.0, 123, 5, false);
        DetectionResult r = new MarkerDetector().detect(img);
        assertThat(r.markers()).hasSize(1);
        assertThat(r.markers().get(0).side()).isEqualTo(5);
        assertThat(r.markers().get(0).polarity()).isEqualTo(Polarity.DARK);
        assertThat(new MarkerDetector(DetectorConfig.defaults().withPolarity(Polarity.LIGHT)).detect(img).markers()).isEmpty();
    }

    @Test
    void blankAndTinyFramesGiveNoMarker() {
        assertThat(new MarkerDetector().detect(new RgbU8(1, 1)).found()).isFalse();
        assertThat(new MarkerDetector().detect(new RgbU8(0, 0)).found()).isFalse();
        RgbU8 white = new RgbU8(64, 48);
        java.util.Arrays.fill(white.data, (byte) 255);
        assertThat(new MarkerDetector().detect(white).found()).isFalse();
        assertThat(new MarkerDetector().detect(new RgbU8(640, 480)).found()).isFalse();
    }
}

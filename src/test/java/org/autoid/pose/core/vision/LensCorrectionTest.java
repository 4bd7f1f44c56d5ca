package org.autoid.pose.core.vision;

import org.autoid.pose.core.geometry.CameraParams;
import org.autoid.pose.core.geometry.ExactCamera;
import org.autoid.pose.core.vision.image.GrayU8;
import org.junit.jupiter.api.Test;

import static org.assertj.core.api.Assertions.assertThat;

class LensCorrectionTest {

    @Test
    void zeroCurvatureIsTheIdentity() {
        CameraParams cam = CameraParams.of(64, 48, 0.5, 40, 30, 0, 0, 0);
        GrayU8 in = new GrayU8(64, 48);
        for (int i = 0; i < in.data.length; i++) in.data[i] = (byte) (i * 7);
        GrayU8 out = new LensCorrection(cam).apply(in, new GrayU8(64, 48));
        assertThat(out.data).isEqualTo(in.data);
    }

    @Test
    void aDotMovedByTheLensComesBackToItsPinholePlace() {
        CameraParams cam = CameraParams.of(320, 240, 0.55, 40, 30.5, 0, 0, -0.08);
        ExactCamera model = new ExactCamera(cam);
        // A point whose undistorted pixel is (280.5, 200.5): the lens draws it nearer the centre.
        double x = (280.5 - cam.cx()) / cam.fx(), y = (200.5 - cam.cy()) / cam.fy();
        double[] raw = model.normalizedToPixel(x, y);
        assertThat(raw[0]).isLessThan(279.5);
        GrayU8 in = new GrayU8(320, 240);
        // A bright 3×3 blob at the raw position.
        int rx = (int) Math.floor(raw[0]), ry = (int) Math.floor(raw[1]);
        for (int j = -1; j <= 1; j++) for (int i = -1; i <= 1; i++) in.set(rx + i, ry + j, 255);
        GrayU8 out = new LensCorrection(cam).apply(in, new GrayU8(320, 240));
        // Brightest corrected pixel is within a pixel of the pinhole position.
        int best = 0, bx = 0, by = 0;
        for (int j = 0; j < 240; j++) for (int i = 0; i < 320; i++) if (out.get(i, j) > best) { best = out.get(i, j); bx = i; by = j; }
        assertThat(Math.abs(bx + 0.5 - (280.5 + (rx + 0.5 - raw[0]))) ).isLessThan(1.5);
        assertThat(Math.abs(by + 0.5 - (200.5 + (ry + 0.5 - raw[1]))) ).isLessThan(1.5);
        assertThat(best).isGreaterThan(200);
    }
}

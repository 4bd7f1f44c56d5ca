package org.autoid.pose.core.geometry;

import java.util.ArrayList;
import java.util.List;

/**
 * The paper's camera parameters, as the camera JSON file holds them (geometry.md):
 * image size, {@code h_c}, fields of view α/β, tilts φ/γ, lens curvature k, principal point.
 * Validated on construction; the message names every bad field.
 */
public record CameraParams(int width, int height, double heightM, double fovXDeg, double fovYDeg,
                           double tiltXDeg, double tiltYDeg, double lensK, double cx, double cy) {

    public CameraParams {
        List<String> bad = new ArrayList<>();
        if (width <= 0) bad.add("width must be > 0 (was " + width + ")");
        if (height <= 0) bad.add("height must be > 0 (was " + height + ")");
        if (!(heightM > 0) || Double.isInfinite(heightM)) bad.add("height_m must be > 0 (was " + heightM + ")");
        if (!(fovXDeg > 0 && fovXDeg < 180)) bad.add("fov_x_deg must be in (0, 180) (was " + fovXDeg + ")");
        if (!(fovYDeg > 0 && fovYDeg < 180)) bad.add("fov_y_deg must be in (0, 180) (was " + fovYDeg + ")");
        if (!(Math.abs(tiltXDeg) < 80)) bad.add("tilt_x_deg must be in (-80, 80) (was " + tiltXDeg + ")");
        if (!(Math.abs(tiltYDeg) < 80)) bad.add("tilt_y_deg must be in (-80, 80) (was " + tiltYDeg + ")");
        if (!(Math.abs(lensK) < 1)) bad.add("lens_k must be in (-1, 1) (was " + lensK + ")");
        if (!Double.isFinite(cx)) bad.add("cx must be a number (was " + cx + ")");
        if (!Double.isFinite(cy)) bad.add("cy must be a number (was " + cy + ")");
        if (!bad.isEmpty()) throw new IllegalArgumentException(String.join("; ", bad));
    }

    /** Parameters with the principal point at the image centre. */
    public static CameraParams of(int width, int height, double heightM, double fovXDeg, double fovYDeg,
                                  double tiltXDeg, double tiltYDeg, double lensK) {
        return new CameraParams(width, height, heightM, fovXDeg, fovYDeg, tiltXDeg, tiltYDeg, lensK, width / 2.0, height / 2.0);
    }

    /** fov_y for square pixels given fov_x and the image aspect. */
    public static double squarePixelFovY(double fovXDeg, int width, int height) {
        return Math.toDegrees(2 * Math.atan(Math.tan(Math.toRadians(fovXDeg) / 2) * height / width));
    }

    /**
     * The paper's rig (§5.1 and issue targets): 320×240, 0.55 m up, 40° across, 5° tilt, k = -0.05;
     * the vertical field follows from square pixels.
     */
    public static CameraParams paperRig() {
        return of(320, 240, 0.55, 40, squarePixelFovY(40, 320, 240), 5, 0, -0.05);
    }

    /** The same rig at another resolution (fields of view kept, principal point centred). */
    public CameraParams withSize(int w, int h) {
        return new CameraParams(w, h, heightM, fovXDeg, fovYDeg, tiltXDeg, tiltYDeg, lensK, cx * w / width, cy * h / height);
    }

    public double fx() { return (width / 2.0) / Math.tan(Math.toRadians(fovXDeg) / 2); }
    public double fy() { return (height / 2.0) / Math.tan(Math.toRadians(fovYDeg) / 2); }
}

package org.autoid.pose.core.pose;

import java.util.Arrays;
import java.util.Locale;

/**
 * Accuracy against ground truth over a set of frames: detection rate, wrong sides, and the
 * median / 95th percentile / maximum of the position error (mm, in the table plane) and of the
 * yaw error (degrees, wrapped to ±180).
 */
public final class ErrorTable {
    private int frames, detected, wrongSide;
    private double[] pos = new double[64], yaw = new double[64];
    private int n;

    /** Records a frame with no pose. */
    public void missed() { frames++; }

    /** Records a pose against the truth. A wrong side counts, but not into the error figures. */
    public void add(int sideTruth, double xTruth, double yTruth, double yawTruthDeg, int side, double x, double y, double yawDeg) {
        frames++;
        detected++;
        if (side != sideTruth) { wrongSide++; return; }
        if (n == pos.length) { pos = Arrays.copyOf(pos, n * 2); yaw = Arrays.copyOf(yaw, n * 2); }
        pos[n] = Math.hypot(x - xTruth, y - yTruth) * 1000;
        yaw[n] = Math.abs(angleDiff(yawDeg, yawTruthDeg));
        n++;
    }

    public static double angleDiff(double a, double b) {
        double d = ((a - b) % 360 + 540) % 360 - 180;
        return d;
    }

    public int frames() { return frames; }
    public int detected() { return detected; }
    public int wrongSides() { return wrongSide; }
    public double detectionRate() { return frames == 0 ? 0 : (double) detected / frames; }
    public double[] positionErrorsMm() { return Arrays.copyOf(pos, n); }
    public double[] yawErrorsDeg() { return Arrays.copyOf(yaw, n); }

    /** {median, p95, max} of a sample, NaN when empty. */
    public static double[] stats(double[] v) {
        if (v.length == 0) return new double[] {Double.NaN, Double.NaN, Double.NaN};
        double[] s = v.clone();
        Arrays.sort(s);
        return new double[] {quantile(s, 0.5), quantile(s, 0.95), s[s.length - 1]};
    }

    /** Linear-interpolated quantile of a sorted sample. */
    public static double quantile(double[] sorted, double q) {
        double pos = q * (sorted.length - 1);
        int i = (int) Math.floor(pos);
        if (i + 1 >= sorted.length) return sorted[sorted.length - 1];
        return sorted[i] + (pos - i) * (sorted[i + 1] - sorted[i]);
    }

    public static String header() {
        return "| suite | frames | detected | wrong sides | pos median mm | pos p95 mm | pos max mm | yaw median ° | yaw p95 ° | yaw max ° |\n"
             + "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|";
    }

    /** One Markdown table row. */
    public String row(String name) {
        double[] p = stats(positionErrorsMm()), y = stats(yawErrorsDeg());
        return String.format(Locale.ROOT, "| %s | %d | %.1f %% | %d | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f |",
                name, frames, 100 * detectionRate(), wrongSide, p[0], p[1], p[2], y[0], y[1], y[2]);
    }
}

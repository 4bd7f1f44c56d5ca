package org.autoid.pose.core.vision;

/**
 * Knobs of the {@link MarkerDetector}. Defaults suit 320×240 up to 1920×1080 frames.
 *
 * @param polarity        which marker prints to look for
 * @param minModulePx     smallest module accepted (pixels); below ~2.5 the cells cannot be read
 * @param maxAreaFraction largest collection, as a fraction of the frame
 * @param aspectTolerance accepted relative deviation of the filled bar's aspect from 7:3
 * @param localFallback   use the tile threshold when the global one finds nothing
 */
public record DetectorConfig(Polarity polarity, double minModulePx, double maxAreaFraction, double aspectTolerance,
                             boolean localFallback) {
    public static DetectorConfig defaults() { return new DetectorConfig(Polarity.AUTO, 2.2, 0.25, 0.22, true); }

    public DetectorConfig withPolarity(Polarity p) { return new DetectorConfig(p, minModulePx, maxAreaFraction, aspectTolerance, localFallback); }
}

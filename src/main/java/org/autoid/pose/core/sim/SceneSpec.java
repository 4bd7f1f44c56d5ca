package org.autoid.pose.core.sim;

import org.autoid.pose.core.geometry.BoxDimensions;
import org.autoid.pose.core.geometry.CameraParams;
import org.autoid.pose.core.geometry.Pose;
import org.autoid.pose.core.geometry.Side;
import org.autoid.pose.core.vision.Polarity;

import java.util.Objects;

/**
 * Everything that determines one synthetic frame. Immutable; the same spec always renders to the
 * same bytes, because every random choice (noise, clutter) is drawn from a
 * {@link java.util.SplittableRandom} seeded with {@link #seed}.
 *
 * @param camera         the camera (geometry.md); the image has its width × height
 * @param box            box dimensions and marker module (marker.md)
 * @param pose           the box's pose, normally {@link Pose#resting}; ignored when {@code boxVisible} is false
 * @param boxVisible     false renders the table (and clutter) only; the ground truth is then absent
 * @param polarity       {@link Polarity#LIGHT} (light marker on the dark face, the paper's case) or
 *                       {@link Polarity#DARK} (dark marker on a light label covering the whole face)
 * @param colours        table, face and marker colours
 * @param supersampling  s: edge pixels are integrated with s × s samples (1 = no antialiasing)
 * @param gain           exposure multiplier applied to all intensities before clipping (1 = nominal)
 * @param noiseSigma     additive Gaussian noise, in 8-bit grey levels, independent per channel
 * @param blurSigma      Gaussian blur of the optics, in pixels (0 = none)
 * @param gradient       linear illumination gradient across the image
 * @param shadow         a straight dark band across the image
 * @param motion         linear motion blur
 * @param clutter        non-marker objects on the table, for false-positive tests
 * @param jpegQuality    0 = none; 1..100 = the adapter round-trips the frame through JPEG at this quality
 *                       (the core renderer ignores it: core stays free of ImageIO)
 * @param seed           seed of all randomness
 * @param highlight      a specular highlight (glare of a lamp on a glossy surface), added light that may saturate
 * @param vignetting     light fall-off toward the image corners, 0 = none (see {@link #VIGNETTING})
 * @param secondBox      another marked box in view, with its own dimensions and module
 * @param hand           a hand-like occluder held above the table
 */
public record SceneSpec(CameraParams camera, BoxDimensions box, Pose pose, boolean boxVisible,
                        Polarity polarity, Colours colours, int supersampling, double gain,
                        double noiseSigma, double blurSigma, Gradient gradient, ShadowBand shadow,
                        MotionBlur motion, Clutter clutter, int jpegQuality, long seed,
                        Highlight highlight, double vignetting, SecondBox secondBox, Hand hand) {

    /**
     * Vignetting multiplies the light by {@code 1 − vignetting · (r / r_corner)²}, r the distance
     * from the image centre: {@code vignetting} is the fraction lost in the corners.
     */
    public static final String VIGNETTING = "1 - vignetting * (r / r_corner)^2";

    public SceneSpec {
        Objects.requireNonNull(camera, "camera");
        Objects.requireNonNull(box, "box");
        Objects.requireNonNull(polarity, "polarity");
        Objects.requireNonNull(colours, "colours");
        Objects.requireNonNull(gradient, "gradient");
        Objects.requireNonNull(shadow, "shadow");
        Objects.requireNonNull(motion, "motion");
        Objects.requireNonNull(clutter, "clutter");
        if (boxVisible) Objects.requireNonNull(pose, "pose (required when the box is visible)");
        if (polarity == Polarity.AUTO) throw new IllegalArgumentException("a rendered marker is LIGHT or DARK, not AUTO");
        if (supersampling < 1 || supersampling > 16) throw new IllegalArgumentException("supersampling must be 1..16, was " + supersampling);
        if (!(gain > 0) || Double.isInfinite(gain)) throw new IllegalArgumentException("gain must be > 0, was " + gain);
        if (!(noiseSigma >= 0) || Double.isInfinite(noiseSigma)) throw new IllegalArgumentException("noiseSigma must be >= 0, was " + noiseSigma);
        if (!(blurSigma >= 0) || blurSigma > 50) throw new IllegalArgumentException("blurSigma must be in [0, 50], was " + blurSigma);
        if (jpegQuality < 0 || jpegQuality > 100) throw new IllegalArgumentException("jpegQuality must be 0 (none) or 1..100, was " + jpegQuality);
        Objects.requireNonNull(highlight, "highlight");
        Objects.requireNonNull(secondBox, "secondBox");
        Objects.requireNonNull(hand, "hand");
        if (!(vignetting >= 0 && vignetting < 1)) throw new IllegalArgumentException("vignetting must be in [0, 1), was " + vignetting);
    }

    /** A builder with the defaults: paper rig, 0.10 × 0.05 × 0.05 m box (default module), side 1 up at the origin, clean image. */
    public static Builder builder() { return new Builder(); }

    public Builder toBuilder() { return new Builder(this); }

    /** Colours as 0xRRGGBB; marker levels are grey levels 0..255. */
    public record Colours(int tableRgb, int faceRgb, int markerLight, int markerDark) {
        /** Mid-grey table, near-black box face, white print; dark cells show the face (the paper's box). */
        public static final Colours DEFAULT = new Colours(0x8C8478, 0x2A2A2E, 230, 42);

        public Colours {
            if (markerLight < 0 || markerLight > 255 || markerDark < 0 || markerDark > 255)
                throw new IllegalArgumentException("marker levels must be 0..255");
        }
    }

    /**
     * Illumination {@code 1 + strength · p}, where {@code p ∈ [-1, 1]} is the position along the image
     * direction {@code angleDeg} (counter-clockwise on screen from +u, like the image angle), scaled
     * by the half-diagonal from the image centre.
     */
    public record Gradient(double strength, double angleDeg) {
        public static final Gradient NONE = new Gradient(0, 0);
        public Gradient {
            if (!(Math.abs(strength) < 1)) throw new IllegalArgumentException("gradient strength must be in (-1, 1), was " + strength);
        }
    }

    /**
     * A straight band through image point (u, v) along {@code angleDeg} (counter-clockwise on screen from +u),
     * {@code widthPx} wide, multiplying the light by {@code 1 - darkness} inside; edges are antialiased over one pixel.
     */
    public record ShadowBand(double u, double v, double angleDeg, double widthPx, double darkness) {
        public static final ShadowBand NONE = new ShadowBand(0, 0, 0, 0, 0);
        public ShadowBand {
            if (!(darkness >= 0 && darkness <= 1)) throw new IllegalArgumentException("shadow darkness must be in [0, 1], was " + darkness);
            if (!(widthPx >= 0)) throw new IllegalArgumentException("shadow width must be >= 0, was " + widthPx);
        }
        public boolean active() { return darkness > 0 && widthPx > 0; }
    }

    /** Uniform linear motion blur over {@code lengthPx} along {@code angleDeg} (counter-clockwise on screen from +u). */
    public record MotionBlur(double lengthPx, double angleDeg) {
        public static final MotionBlur NONE = new MotionBlur(0, 0);
        public MotionBlur {
            if (!(lengthPx >= 0) || lengthPx > 200) throw new IllegalArgumentException("motion blur length must be in [0, 200] px, was " + lengthPx);
        }
        public boolean active() { return lengthPx > 0.5; }
    }

    /**
     * Objects lying on the table that are not markers: solid rectangles of random grey, solid light
     * bars (about marker-sized, but with no cells: they read 11111, which marker.md rejects) and
     * blocks of text-like glyphs with strokes thinner than a module.
     */
    public record Clutter(int rectangles, int lightBars, int textBlocks) {
        public static final Clutter NONE = new Clutter(0, 0, 0);
        public Clutter {
            if (rectangles < 0 || lightBars < 0 || textBlocks < 0 || rectangles + lightBars + textBlocks > 200)
                throw new IllegalArgumentException("clutter counts must be >= 0 and at most 200 in all");
        }
        public boolean any() { return rectangles + lightBars + textBlocks > 0; }
    }

    /**
     * A specular highlight: the lamp's glare on a glossy surface, light <em>added</em> to what the
     * surface reflects (so it can exceed white and clip at 255). An elliptical Gaussian centred at
     * image point (u, v), standard deviations {@code sigmaMajorPx} along {@code angleDeg}
     * (counter-clockwise on screen from +u) and {@code sigmaMinorPx} across, {@code peak} grey levels
     * at its centre.
     */
    public record Highlight(double u, double v, double sigmaMajorPx, double sigmaMinorPx, double angleDeg, double peak) {
        public static final Highlight NONE = new Highlight(0, 0, 1, 1, 0, 0);
        public Highlight {
            if (!(sigmaMajorPx > 0) || !(sigmaMinorPx > 0)) throw new IllegalArgumentException("highlight sigmas must be > 0, were " + sigmaMajorPx + ", " + sigmaMinorPx);
            if (!(peak >= 0) || peak > 2000) throw new IllegalArgumentException("highlight peak must be in [0, 2000] grey levels, was " + peak);
        }
        public boolean active() { return peak > 0; }

        /** Grey levels added at image point (u, v). */
        public double at(double pu, double pv) {
            double a = Math.toRadians(angleDeg), ca = Math.cos(a), sa = -Math.sin(a);
            double du = pu - u, dv = pv - v;
            double p = du * ca + dv * sa, q = -du * sa + dv * ca;
            return peak * Math.exp(-0.5 * (p * p / (sigmaMajorPx * sigmaMajorPx) + q * q / (sigmaMinorPx * sigmaMinorPx)));
        }
    }

    /**
     * Another box in view, resting on the table with its own dimensions and module (its markers
     * per marker.md, in the scene's polarity and colours). It is not in the ground truth.
     */
    public record SecondBox(BoxDimensions box, Pose pose) {
        public static final SecondBox NONE = new SecondBox(null, null);
        public SecondBox {
            if ((box == null) != (pose == null)) throw new IllegalArgumentException("a second box needs both dimensions and pose");
        }
        public boolean active() { return box != null; }
    }

    /**
     * A hand held above the table (nearer the camera than anything else), drawn in image space: a
     * palm of {@code palmPx} diameter centred at (u, v), four fingers and a thumb pointing along
     * {@code angleDeg} (counter-clockwise on screen from +u), skin colour {@code rgb}. Its outline is
     * antialiased analytically (round-ended strokes).
     */
    public record Hand(double u, double v, double angleDeg, double palmPx, int rgb) {
        public static final Hand NONE = new Hand(0, 0, 0, 0, 0xC8A088);
        public Hand {
            if (!(palmPx >= 0)) throw new IllegalArgumentException("hand size must be >= 0, was " + palmPx);
        }
        public boolean active() { return palmPx > 0; }
    }

    public static final class Builder {
        private CameraParams camera = CameraParams.paperRig();
        private BoxDimensions box = BoxDimensions.of(0.10, 0.05, 0.05);
        private Side side = Side.TOP;
        private double x, y, yawDeg;
        private Pose pose; // explicit pose overrides (side, x, y, yaw)
        private boolean boxVisible = true;
        private Polarity polarity = Polarity.LIGHT;
        private Colours colours = Colours.DEFAULT;
        private int supersampling = 3;
        private double gain = 1, noiseSigma, blurSigma;
        private Gradient gradient = Gradient.NONE;
        private ShadowBand shadow = ShadowBand.NONE;
        private MotionBlur motion = MotionBlur.NONE;
        private Clutter clutter = Clutter.NONE;
        private int jpegQuality;
        private long seed = 1;
        private Highlight highlight = Highlight.NONE;
        private double vignetting;
        private SecondBox secondBox = SecondBox.NONE;
        private Hand hand = Hand.NONE;

        private Builder() {}

        private Builder(SceneSpec s) {
            camera = s.camera; box = s.box; pose = s.pose; boxVisible = s.boxVisible; polarity = s.polarity;
            if (pose != null) { side = pose.sideUp(); x = pose.centre().x(); y = pose.centre().y(); yawDeg = pose.yawDeg(); }
            colours = s.colours; supersampling = s.supersampling; gain = s.gain; noiseSigma = s.noiseSigma;
            blurSigma = s.blurSigma; gradient = s.gradient; shadow = s.shadow; motion = s.motion; clutter = s.clutter;
            jpegQuality = s.jpegQuality; seed = s.seed;
            highlight = s.highlight; vignetting = s.vignetting; secondBox = s.secondBox; hand = s.hand;
        }

        public Builder camera(CameraParams v) { camera = v; return this; }
        /** Changing the box re-derives a resting pose from (side, x, y, yaw) so the box still rests on the table. */
        public Builder box(BoxDimensions v) { box = v; pose = null; return this; }
        /** The box rests on the table with {@code sideUp} facing up, centred over (x, y), marker axis at yaw. */
        public Builder resting(Side sideUp, double x, double y, double yawDeg) {
            this.side = sideUp; this.x = x; this.y = y; this.yawDeg = yawDeg; this.pose = null; return this;
        }
        /** An explicit pose (e.g. not resting); normally use {@link #resting}. */
        public Builder pose(Pose v) { pose = v; return this; }
        public Builder boxVisible(boolean v) { boxVisible = v; return this; }
        public Builder polarity(Polarity v) { polarity = v; return this; }
        public Builder colours(Colours v) { colours = v; return this; }
        public Builder supersampling(int v) { supersampling = v; return this; }
        public Builder gain(double v) { gain = v; return this; }
        public Builder noiseSigma(double v) { noiseSigma = v; return this; }
        public Builder blurSigma(double v) { blurSigma = v; return this; }
        public Builder gradient(Gradient v) { gradient = v; return this; }
        public Builder gradient(double strength, double angleDeg) { gradient = new Gradient(strength, angleDeg); return this; }
        public Builder shadow(ShadowBand v) { shadow = v; return this; }
        public Builder motion(MotionBlur v) { motion = v; return this; }
        public Builder motion(double lengthPx, double angleDeg) { motion = new MotionBlur(lengthPx, angleDeg); return this; }
        public Builder clutter(Clutter v) { clutter = v; return this; }
        public Builder clutter(int rectangles, int lightBars, int textBlocks) { clutter = new Clutter(rectangles, lightBars, textBlocks); return this; }
        public Builder jpegQuality(int v) { jpegQuality = v; return this; }
        public Builder seed(long v) { seed = v; return this; }
        public Builder highlight(Highlight v) { highlight = v; return this; }
        public Builder vignetting(double v) { vignetting = v; return this; }
        public Builder secondBox(SecondBox v) { secondBox = v; return this; }
        public Builder hand(Hand v) { hand = v; return this; }

        public SceneSpec build() {
            Pose p = pose != null ? pose : Pose.resting(box, side, x, y, yawDeg);
            return new SceneSpec(camera, box, p, boxVisible, polarity, colours, supersampling, gain, noiseSigma,
                    blurSigma, gradient, shadow, motion, clutter, jpegQuality, seed, highlight, vignetting, secondBox, hand);
        }
    }
}

package org.autoid.pose.core.vision;

import org.autoid.pose.core.geometry.Side;
import org.autoid.pose.core.sim.GroundTruth;
import org.autoid.pose.core.sim.ImagePoint;
import org.autoid.pose.core.sim.RenderedScene;
import org.autoid.pose.core.sim.SceneRenderer;
import org.autoid.pose.core.sim.SceneSpec;
import org.autoid.pose.core.sim.SceneSuites;
import org.autoid.pose.core.vision.image.GrayU8;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.EnumSource;

import java.util.SplittableRandom;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

/**
 * The blur model on its own: rendered markers smeared by 1.5–2 modules of motion, which the cell
 * sampler cannot read, started from corners off by up to half a pixel.
 */
class BlurModelReaderTest {

    private static final double[] MARKER = {-3.5, -1.5, 3.5, -1.5, 3.5, 1.5, -3.5, 1.5};

    private static RenderedScene scene(Side side, double yaw, double motionPx, double motionDeg, long seed) {
        SplittableRandom rng = new SplittableRandom(seed);
        double[] xy = SceneSuites.placeMarkerInFrame(org.autoid.pose.core.geometry.CameraParams.paperRig(), SceneSuites.paperBox(), side, yaw, rng);
        return SceneRenderer.render(SceneSpec.builder().box(SceneSuites.paperBox()).resting(side, xy[0], xy[1], yaw)
                .noiseSigma(2).blurSigma(0.5).motion(motionPx, motionDeg).seed(seed).build());
    }

    private static double[] trueCorners(GroundTruth gt) {
        double[] k = new double[8];
        for (int i = 0; i < 4; i++) { ImagePoint p = gt.corners().get(i); k[2 * i] = p.u(); k[2 * i + 1] = p.v(); }
        return k;
    }

    private static GrayU8 gray(RenderedScene s) {
        GrayU8 g = new GrayU8(s.image().width, s.image().height);
        GrayConverter.convert(s.image(), g, new int[256]);
        return g;
    }

    @ParameterizedTest(name = "side {0}")
    @EnumSource(Side.class)
    void readsEverySideThroughEightPixelsOfMotion(Side side) {
        SplittableRandom rng = new SplittableRandom(side.number);
        for (int t = 0; t < 3; t++) {
            double motionDeg = rng.nextDouble(0, 180);
            RenderedScene s = scene(side, rng.nextDouble(0, 360), 8, motionDeg, rng.nextLong());
            double[] truth = trueCorners(s.truth());
            double[] start = truth.clone();
            for (int i = 0; i < 8; i++) start[i] += rng.nextDouble(-0.5, 0.5);
            GrayU8 g = gray(s);
            // The cell sampler mostly gives up on this much blur (that is why the model exists); when it reads, it reads right.
            SideReader.Reading sampled = new SideReader().read(g, Homography.fit(MARKER, start), 10, true);
            if (sampled != null) assertThat(sampled.side()).isEqualTo(side.number);

            BlurModelReader reader = new BlurModelReader();
            BlurModelReader.Reading r = reader.read(g, start, 10, true);
            assertThat(r).as("reading, failure: %s", reader.lastFailure()).isNotNull();
            assertThat(r.side()).isEqualTo(side.number);
            assertThat(r.reversed()).isFalse(); // the corners were given in the marker's own order
            assertThat(r.blurPx()).isCloseTo(8, within(1.5));
            double dAngle = Math.abs(r.blurDeg() - motionDeg) % 180;
            assertThat(Math.min(dAngle, 180 - dAngle)).as("blur direction, deg").isLessThan(12);
            // The fit moves the corners toward the truth.
            assertThat(rms(r.corners(), truth)).isLessThan(0.25).isLessThan(rms(start, truth));
        }
    }

    @Test
    void readsTheReversedOrderWhenTheCornersStartAtTheStopEnd() {
        RenderedScene s = scene(Side.FRONT, 30, 7, 10, 3);
        double[] k = trueCorners(s.truth());
        double[] turned = {k[4], k[5], k[6], k[7], k[0], k[1], k[2], k[3]};
        BlurModelReader.Reading r = new BlurModelReader().read(gray(s), turned, 10, true);
        assertThat(r).isNotNull();
        assertThat(r.reversed()).isTrue();
        assertThat(r.side()).isEqualTo(Side.FRONT.number);
    }

    @Test
    void aFaceWithoutAMarkerOrTheWrongPolarityIsNotRead() {
        RenderedScene s = scene(Side.TOP, 0, 8, 45, 9);
        GrayU8 g = gray(s);
        double[] k = trueCorners(s.truth());
        BlurModelReader reader = new BlurModelReader();
        assertThat(reader.read(g, k, 10, false)).as("dark polarity on a light marker").isNull();
        assertThat(reader.lastFailure()).isNotBlank();
        // The same rectangle moved onto the plain dark face beside the marker.
        double[] off = k.clone();
        double du = (k[6] - k[0]) * 1.0, dv = (k[7] - k[1]) * 1.0; // one marker height across its axis
        for (int i = 0; i < 4; i++) { off[2 * i] += du; off[2 * i + 1] += dv; }
        assertThat(reader.read(g, off, 10, true)).as("plain face").isNull();
        assertThat(reader.lastFailure()).contains("blur model");
    }

    private static double rms(double[] a, double[] b) {
        double s = 0;
        for (int i = 0; i < 8; i += 2) s += (a[i] - b[i]) * (a[i] - b[i]) + (a[i + 1] - b[i + 1]) * (a[i + 1] - b[i + 1]);
        return Math.sqrt(s / 4);
    }
}

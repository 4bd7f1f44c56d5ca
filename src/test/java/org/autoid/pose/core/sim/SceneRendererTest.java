package org.autoid.pose.core.sim;

import org.autoid.pose.core.geometry.BoxDimensions;
import org.autoid.pose.core.geometry.CameraParams;
import org.autoid.pose.core.geometry.ExactCamera;
import org.autoid.pose.core.geometry.Pose;
import org.autoid.pose.core.geometry.Side;
import org.autoid.pose.core.geometry.Vec3;
import org.autoid.pose.core.vision.Polarity;
import org.autoid.pose.core.vision.image.RgbU8;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.EnumSource;

import java.util.Arrays;
import java.util.List;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

class SceneRendererTest {

    static final CameraParams UNTILTED = CameraParams.of(320, 240, 0.55, 40, CameraParams.squarePixelFovY(40, 320, 240), 0, 0, -0.05);
    static final int LIGHT = SceneSpec.Colours.DEFAULT.markerLight(), DARK = SceneSpec.Colours.DEFAULT.markerDark();

    /** Grey level (red channel) of the pixel containing continuous point (u, v) — geometry.md: pixel (i, j) covers [i, i+1). */
    static int at(RgbU8 img, double u, double v) { return img.data[img.index((int) Math.floor(u), (int) Math.floor(v))] & 0xFF; }

    /** Projects marker point (mx, my) in modules of the up face, independently of the renderer. */
    static double[] project(SceneSpec s, double mx, double my) {
        Side side = s.pose().sideUp();
        double u = s.box().module();
        Vec3 p = side.normal.times(side.verticalExtent(s.box()) / 2).plus(side.markerAxis.times(mx * u)).plus(side.markerYAxis().times(my * u));
        return new ExactCamera(s.camera()).project(s.pose().toWorld(p));
    }

    @ParameterizedTest
    @EnumSource(Side.class)
    void cellsFrameAndQuietZoneHaveTheSideCode(Side side) {
        for (double yaw : new double[] {0, 37, 90, 181, 300}) {
            SceneSpec s = SceneSpec.builder().resting(side, 0.03, -0.02, yaw).build();
            RenderedScene r = SceneRenderer.render(s);
            GroundTruth gt = r.truth();
            boolean[] bits = MarkerPattern.bits(side);
            assertThat(gt.cellBits()).containsExactly(bits[0], bits[1], bits[2], bits[3], bits[4]);
            assertThat(bits[0]).isTrue();
            assertThat(bits[4]).isFalse();
            for (int i = 0; i < 5; i++) {
                ImagePoint c = gt.cellCentres().get(i);
                double[] q = project(s, -2 + i, 0);
                assertThat(c.u()).isCloseTo(q[0], within(1e-9));
                int g = at(r.image(), c.u(), c.v());
                if (bits[i]) assertThat(g).as("side %s yaw %s cell %d light", side, yaw, i).isGreaterThan(200);
                else assertThat(g).as("side %s yaw %s cell %d dark", side, yaw, i).isLessThan(60);
            }
            // Frame band light, quiet zone the dark face (marker.md "Shape").
            for (double[] m : new double[][] {{-3, 0}, {3, 0}, {0, 1}, {0, -1}, {-3, 1}, {3, -1}}) {
                double[] q = project(s, m[0], m[1]);
                assertThat(at(r.image(), q[0], q[1])).as("frame %s", Arrays.toString(m)).isGreaterThan(200);
            }
            for (double[] m : new double[][] {{-4.2, 0}, {4.2, 0}, {0, 2.1}, {0, -2.1}}) {
                double[] q = project(s, m[0], m[1]);
                assertThat(at(r.image(), q[0], q[1])).as("quiet zone %s", Arrays.toString(m)).isLessThan(60);
            }
        }
    }

    @Test
    void nominalSuiteCellsReadBackAtGroundTruthCentres() {
        for (SceneSpec s : SceneSuites.nominal(40, 11)) {
            RenderedScene r = SceneRenderer.render(s);
            GroundTruth gt = r.truth();
            assertThat(gt.markerInFrame()).isTrue();
            boolean[] bits = gt.cellBits();
            for (int i = 0; i < 5; i++) {
                int g = at(r.image(), gt.cellCentres().get(i).u(), gt.cellCentres().get(i).v());
                if (bits[i]) assertThat(g).isGreaterThan((LIGHT + DARK) / 2 + 40);
                else assertThat(g).isLessThan((LIGHT + DARK) / 2 - 40);
            }
        }
    }

    @Test
    void untiltedCentredBoxIsAtTheImageCentreWithAngleEqualToYaw() {
        GroundTruth gt0 = SceneRenderer.groundTruth(SceneSpec.builder().camera(UNTILTED).resting(Side.TOP, 0, 0, 0).build());
        assertThat(gt0.centreU()).isCloseTo(160, within(1e-9));
        assertThat(gt0.centreV()).isCloseTo(120, within(1e-9));
        assertThat(gt0.angleImgDeg()).isCloseTo(0, within(1e-6));
        GroundTruth gt90 = SceneRenderer.groundTruth(SceneSpec.builder().camera(UNTILTED).resting(Side.TOP, 0, 0, 90).build());
        assertThat(gt90.angleImgDeg()).isCloseTo(90, within(1e-6));
        GroundTruth gt200 = SceneRenderer.groundTruth(SceneSpec.builder().camera(UNTILTED).resting(Side.LEFT, 0, 0, 200).build());
        assertThat(gt200.angleImgDeg()).isCloseTo(200, within(1e-6));
        // The rendered image agrees: the centre cell (bit 2 of side 1 = 0) is dark, start cell at +u is... left of centre for yaw 0.
        RenderedScene r = SceneRenderer.render(SceneSpec.builder().camera(UNTILTED).resting(Side.TOP, 0, 0, 0).build());
        double m = r.truth().modulePx();
        assertThat(at(r.image(), 160 - 2 * m, 120)).isGreaterThan(200); // start cell, at −x, light
        assertThat(at(r.image(), 160 + 2 * m, 120)).isLessThan(60);     // stop cell, at +x, dark
    }

    @Test
    void modulePxMatchesPinholeScaleWithoutLens() {
        CameraParams cam = CameraParams.of(320, 240, 0.55, 40, CameraParams.squarePixelFovY(40, 320, 240), 0, 0, 0);
        BoxDimensions box = new BoxDimensions(0.10, 0.05, 0.05, 0.005);
        GroundTruth gt = SceneRenderer.groundTruth(SceneSpec.builder().camera(cam).box(box).resting(Side.TOP, 0, 0, 30).build());
        assertThat(gt.modulePx()).isCloseTo(0.005 * cam.fx() / 0.5, within(1e-9));
    }

    @Test
    void cornersAreOrderedAndTheirDiagonalsMeetAtTheCentreWithoutLens() {
        CameraParams cam = CameraParams.of(320, 240, 0.55, 40, CameraParams.squarePixelFovY(40, 320, 240), 12, -7, 0);
        for (Side side : Side.values()) {
            for (double yaw : new double[] {0, 63, 145, 277}) {
                SceneSpec s = SceneSpec.builder().camera(cam).resting(side, 0.04, 0.03, yaw).build();
                GroundTruth gt = SceneRenderer.groundTruth(s);
                List<ImagePoint> c = gt.corners();
                double[][] ms = {{-3.5, -1.5}, {3.5, -1.5}, {3.5, 1.5}, {-3.5, 1.5}};
                for (int i = 0; i < 4; i++) {
                    double[] q = project(s, ms[i][0], ms[i][1]);
                    assertThat(c.get(i).u()).isCloseTo(q[0], within(1e-9));
                    assertThat(c.get(i).v()).isCloseTo(q[1], within(1e-9));
                }
                ImagePoint x = intersect(c.get(0), c.get(2), c.get(1), c.get(3));
                assertThat(x.distance(gt.centre())).as("side %s yaw %s", side, yaw).isLessThan(0.01);
            }
        }
    }

    static ImagePoint intersect(ImagePoint a, ImagePoint b, ImagePoint c, ImagePoint d) {
        double x1 = b.u() - a.u(), y1 = b.v() - a.v(), x2 = d.u() - c.u(), y2 = d.v() - c.v();
        double den = x1 * y2 - y1 * x2;
        double t = ((c.u() - a.u()) * y2 - (c.v() - a.v()) * x2) / den;
        return new ImagePoint(a.u() + t * x1, a.v() + t * y1);
    }

    @Test
    void sameSpecSameBytesOtherSeedOtherNoise() {
        SceneSpec s = SceneSpec.builder().resting(Side.BACK, 0.02, 0.01, 40).noiseSigma(5).blurSigma(0.7)
                .clutter(3, 2, 2).gradient(0.3, 20).motion(3, 45).seed(42).build();
        byte[] a = SceneRenderer.render(s).image().data, b = SceneRenderer.render(s).image().data;
        assertThat(a).isEqualTo(b);
        byte[] c = SceneRenderer.render(s.toBuilder().seed(43).build()).image().data;
        assertThat(c).isNotEqualTo(a);
        // Without noise or clutter, the seed changes nothing.
        SceneSpec clean = SceneSpec.builder().resting(Side.BACK, 0.02, 0.01, 40).seed(1).build();
        assertThat(SceneRenderer.render(clean.toBuilder().seed(2).build()).image().data).isEqualTo(SceneRenderer.render(clean).image().data);
    }

    @Test
    void darkPolarityInvertsTheMarkerOnALightLabel() {
        SceneSpec light = SceneSpec.builder().resting(Side.RIGHT, 0.01, 0.02, 120).build();
        SceneSpec dark = light.toBuilder().polarity(Polarity.DARK).build();
        RenderedScene rl = SceneRenderer.render(light), rd = SceneRenderer.render(dark);
        assertThat(rd.truth().centre()).isEqualTo(rl.truth().centre());
        for (ImagePoint c : rl.truth().cellCentres()) {
            int gl = at(rl.image(), c.u(), c.v()), gd = at(rd.image(), c.u(), c.v());
            assertThat(gl + gd).isCloseTo(LIGHT + DARK, within(4));
            assertThat(Math.abs(gl - gd)).isGreaterThan(150);
        }
        double[] frame = project(light, 3, 1), quiet = project(light, 4.2, 0);
        assertThat(at(rd.image(), frame[0], frame[1])).isLessThan(60);
        assertThat(at(rd.image(), quiet[0], quiet[1])).isGreaterThan(200); // the label covers the face
    }

    @Test
    void sideFacesAndTheirMarkersAreRenderedUnderStrongTilt() {
        CameraParams tilted = CameraParams.of(320, 240, 0.55, 40, CameraParams.squarePixelFovY(40, 320, 240), 20, 0, -0.05);
        // Tilt 20° toward +x centres the view on x = 0.55 · tan 20° = 0.2 m; a box there, seen from the optical
        // centre above x = 0, shows its −x face (side 5 at yaw 0) as well as the top.
        SceneSpec s = SceneSpec.builder().camera(tilted).resting(Side.TOP, 0.2, 0.0, 0).build();
        byte[] map = SceneRenderer.sideMap(s);
        RgbU8 img = SceneRenderer.render(s).image();
        int[] count = new int[7];
        int sideLight = 0;
        for (int i = 0; i < map.length; i++) {
            count[map[i]]++;
            if (map[i] != 0 && map[i] != 1 && (img.data[3 * i] & 0xFF) > 100) sideLight++;
        }
        assertThat(count[1]).isGreaterThan(500);
        assertThat(count[5]).as("side 5 pixels %s", Arrays.toString(count)).isGreaterThan(100);
        int sides = count[2] + count[3] + count[4] + count[5] + count[6];
        assertThat(sides).as("side-face pixels %s", Arrays.toString(count)).isGreaterThan(100);
        assertThat(sideLight).as("light marker pixels on side faces").isGreaterThan(10);
        // Untilted, straight below the camera, only the top face is seen.
        byte[] below = SceneRenderer.sideMap(SceneSpec.builder().camera(UNTILTED).resting(Side.TOP, 0, 0, 0).build());
        for (byte b : below) assertThat(b).isIn((byte) 0, (byte) 1);
    }

    @Test
    void tableOnlySceneHasNoTruth() {
        RenderedScene r = SceneRenderer.render(SceneSpec.builder().boxVisible(false).clutter(3, 3, 3).build());
        assertThat(r.hasBox()).isFalse();
        assertThat(r.truthIfAny()).isEmpty();
        byte[] map = SceneRenderer.sideMap(SceneSpec.builder().boxVisible(false).build());
        for (byte b : map) assertThat(b).isZero();
    }

    @Test
    void degradationsChangeTheImage() {
        SceneSpec base = SceneSpec.builder().resting(Side.TOP, 0, 0, 10).build();
        byte[] ref = SceneRenderer.render(base).image().data;
        for (SceneSpec s : List.of(base.toBuilder().blurSigma(1).build(), base.toBuilder().gradient(0.4, 0).build(),
                base.toBuilder().shadow(new SceneSpec.ShadowBand(160, 120, 30, 40, 0.5)).build(),
                base.toBuilder().motion(6, 0).build(), base.toBuilder().gain(1.3).build(),
                base.toBuilder().noiseSigma(3).build(), base.toBuilder().clutter(5, 0, 0).build()))
            assertThat(SceneRenderer.render(s).image().data).as(s.toString()).isNotEqualTo(ref);
        // Shadow band: darker inside, unchanged far away.
        RgbU8 sh = SceneRenderer.render(base.toBuilder().shadow(new SceneSpec.ShadowBand(20, 120, 90, 10, 0.5)).build()).image();
        RgbU8 r0 = SceneRenderer.render(base).image();
        assertThat(at(sh, 20, 30)).isCloseTo((int) Math.round(at(r0, 20, 30) * 0.5), within(1));
        assertThat(at(sh, 300, 30)).isEqualTo(at(r0, 300, 30));
        // Gradient toward +u: right brighter than left.
        RgbU8 gr = SceneRenderer.render(base.toBuilder().gradient(0.4, 0).build()).image();
        assertThat(at(gr, 310, 10)).isGreaterThan(at(r0, 310, 10));
        assertThat(at(gr, 10, 10)).isLessThan(at(r0, 10, 10));
    }

    @Test
    void antialiasedEdgesAreIntermediate() {
        SceneSpec s = SceneSpec.builder().camera(UNTILTED).resting(Side.TOP, 0, 0, 17).build();
        RgbU8 img = SceneRenderer.render(s).image();
        int mid = 0;
        for (int i = 0; i < img.width * img.height; i++) {
            int g = img.data[3 * i] & 0xFF;
            if (g > DARK + 10 && g < LIGHT - 10 && g != 0x8C) mid++;
        }
        assertThat(mid).isGreaterThan(50);
        RgbU8 aliased = SceneRenderer.render(s.toBuilder().supersampling(1).build()).image();
        assertThat(aliased.data).isNotEqualTo(img.data);
    }
}

package org.autoid.pose.core.geometry;

import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.DoubleRange;
import net.jqwik.api.constraints.IntRange;
import org.junit.jupiter.api.Test;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

class CameraAndSolverTest {
    static final BoxDimensions BOX = new BoxDimensions(0.10, 0.05, 0.05, 0.005);

    @Test
    void untiltedCameraAxesFollowTheContract() {
        ExactCamera c = new ExactCamera(CameraParams.of(320, 240, 0.55, 40, 30, 0, 0, 0));
        assertThat(c.right().x()).isCloseTo(1, within(1e-12));
        assertThat(c.down().y()).isCloseTo(-1, within(1e-12));
        double[] p = c.project(new Vec3(0, 0, 0));
        assertThat(p[0]).isCloseTo(160, within(1e-9));
        assertThat(p[1]).isCloseTo(120, within(1e-9));
        // +x world is to the right, +y world to the top of the image.
        assertThat(c.project(new Vec3(0.1, 0, 0))[0]).isGreaterThan(160);
        assertThat(c.project(new Vec3(0, 0.1, 0))[1]).isLessThan(120);
        // The image edge is at the half field of view: tan(20°)·0.55 m.
        assertThat(c.project(new Vec3(Math.tan(Math.toRadians(20)) * 0.55, 0, 0))[0]).isCloseTo(320, within(1e-9));
    }

    @Property(tries = 300)
    void projectionAndBackProjectionRoundTrip(@ForAll @DoubleRange(min = -0.15, max = 0.15) double x,
                                              @ForAll @DoubleRange(min = -0.1, max = 0.1) double y,
                                              @ForAll @DoubleRange(min = 0, max = 0.1) double z,
                                              @ForAll @DoubleRange(min = -20, max = 20) double tiltX,
                                              @ForAll @DoubleRange(min = -20, max = 20) double tiltY,
                                              @ForAll @DoubleRange(min = -0.2, max = 0.1) double k) {
        ExactCamera c = new ExactCamera(CameraParams.of(640, 480, 0.55, 40, 30, tiltX, tiltY, k));
        double[] p = c.project(new Vec3(x, y, z));
        Vec3 back = c.pixelToPlane(p[0], p[1], z);
        assertThat(back.x()).isCloseTo(x, within(1e-9));
        assertThat(back.y()).isCloseTo(y, within(1e-9));
    }

    @Property(tries = 300)
    void solverRecoversAPoseFromExactCorners(@ForAll @IntRange(min = 1, max = 6) int side,
                                             @ForAll @DoubleRange(min = 0, max = 360) double yaw,
                                             @ForAll @DoubleRange(min = -0.08, max = 0.08) double x,
                                             @ForAll @DoubleRange(min = -0.05, max = 0.05) double y) {
        ExactCamera cam = new ExactCamera(CameraParams.of(320, 240, 0.55, 40, 30.5, 5, 0, -0.05));
        Pose truth = Pose.resting(BOX, Side.of(side), x, y, yaw);
        Side s = truth.sideUp();
        double u = BOX.module();
        double half = s.verticalExtent(BOX) / 2;
        double[][] m = {{-3.5, -1.5}, {3.5, -1.5}, {3.5, 1.5}, {-3.5, 1.5}};
        double[] corners = new double[8];
        for (int i = 0; i < 4; i++) {
            Vec3 boxPoint = s.normal.times(half).plus(s.markerAxis.times(m[i][0] * u)).plus(s.markerYAxis().times(m[i][1] * u));
            double[] px = cam.project(truth.toWorld(boxPoint));
            corners[2 * i] = px[0]; corners[2 * i + 1] = px[1];
        }
        double[] centre = cam.project(truth.toWorld(s.normal.times(half)));
        PoseEstimate est = new PoseSolver(cam, 0.1).solve(side, centre[0], centre[1], 0, corners, BOX);
        assertThat(est.pose().centre().x()).isCloseTo(x, within(1e-9));
        assertThat(est.pose().centre().y()).isCloseTo(y, within(1e-9));
        assertThat(est.pose().centre().z()).isCloseTo(half, within(1e-12));
        double dyaw = Math.abs(((est.pose().yawDeg() - truth.yawDeg()) % 360 + 540) % 360 - 180);
        assertThat(dyaw).isLessThan(1e-7);
        assertThat(est.moduleFit()).isLessThan(1e-9);
        double[] q1 = est.pose().rotation().quaternion(), q2 = truth.rotation().quaternion();
        for (int i = 0; i < 4; i++) assertThat(q1[i]).isCloseTo(q2[i], within(1e-7));
    }

    @Test
    void restingPoseMapsTheUpSideNormalToPlusZ() {
        for (Side s : Side.values()) {
            Pose p = Pose.resting(BOX, s, 0, 0, 30);
            Vec3 n = p.rotation().apply(s.normal);
            assertThat(n.z()).as("side %s", s).isCloseTo(1, within(1e-12));
            Vec3 a = p.rotation().apply(s.markerAxis);
            assertThat(Math.toDegrees(Math.atan2(a.y(), a.x()))).isCloseTo(30, within(1e-9));
            assertThat(p.sideDown().number).isEqualTo(new int[] {2, 1, 4, 3, 6, 5}[s.number - 1]);
            // Box resting on the table: lowest corner at z = 0.
            double minZ = Double.MAX_VALUE;
            for (int c = 0; c < 8; c++) {
                Vec3 corner = new Vec3(((c & 1) * 2 - 1) * 0.05, ((c >> 1 & 1) * 2 - 1) * 0.025, ((c >> 2 & 1) * 2 - 1) * 0.025);
                minZ = Math.min(minZ, p.toWorld(corner).z());
            }
            assertThat(minZ).isCloseTo(0, within(1e-12));
        }
    }

    @Test
    void quaternionOfKnownRotations() {
        Pose p = Pose.resting(BOX, Side.TOP, 0, 0, 90);
        double[] q = p.rotation().quaternion();
        assertThat(q[0]).isCloseTo(Math.cos(Math.PI / 4), within(1e-12));
        assertThat(q[3]).isCloseTo(Math.sin(Math.PI / 4), within(1e-12));
        Pose b = Pose.resting(BOX, Side.BOTTOM, 0, 0, 0); // flipped about x
        double[] qb = b.rotation().quaternion();
        assertThat(Math.abs(qb[1])).isCloseTo(1, within(1e-12));
    }

    @Test
    void paperModelAgreesWithExactOnAxisAndDriftsOffIt() {
        CameraParams p = CameraParams.of(320, 240, 0.55, 40, 30.5, 5, 0, 0);
        PaperCamera paper = new PaperCamera(p);
        ExactCamera exact = new ExactCamera(p);
        double[] px = exact.project(new Vec3(0.12, 0.08, 0.05));
        Vec3 a = paper.pixelToPlane(px[0], px[1], 0.05), b = exact.pixelToPlane(px[0], px[1], 0.05);
        assertThat(b.x()).isCloseTo(0.12, within(1e-9));
        // The linear footprint map is off by millimetres near the corners of the view.
        assertThat(Math.hypot(a.x() - 0.12, a.y() - 0.08)).isBetween(1e-4, 0.03);
    }

    @Test
    void badCameraParametersNameTheField() {
        org.assertj.core.api.Assertions.assertThatThrownBy(() -> CameraParams.of(320, 240, -1, 200, 30, 0, 0, Double.NaN))
                .hasMessageContaining("height_m").hasMessageContaining("fov_x_deg").hasMessageContaining("lens_k");
    }
}

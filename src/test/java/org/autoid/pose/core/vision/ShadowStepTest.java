package org.autoid.pose.core.vision;

import org.junit.jupiter.api.Test;

import static org.assertj.core.api.Assertions.assertThat;

/** The shadow edge in a marker's dark print (issue 12, p12): flat runs with a sharp step, not a lamp's bump. */
class ShadowStepTest {

    private static double[][] rows(double[] a, double[] b) { return new double[][] {a, b}; }

    @Test
    void aShadowEdgeAcrossTheRowIsFoundWithItsLitSide() {
        // Lit (48) for x = -4 .. -1, shaded (20) beyond, one sample on the edge.
        double[] d = {48, 49, 47, 48, 49, 47, 48, 35, 20, 21, 19, 20, 21, 20, 19, 20, 21};
        double[] flat = {30, 31, 30, 29, 30, 31, 30, 30, 31, 30, 29, 30, 31, 30, 30, 31, 30};
        ShadowStep s = new ShadowStep();
        s.find(rows(d, flat), 17);
        assertThat(s.stepped(0)).isTrue();
        assertThat(s.stepped(1)).isFalse();
        assertThat(s.litAt(0, 2)).isTrue();
        assertThat(s.litAt(0, 12)).isFalse();
        assertThat(s.nearShade(0, 12)).isTrue();
        assertThat(s.litLeft(0)).isTrue();
        assertThat(s.litRight(0)).isFalse();
        assertThat(s.ratio(0)).isBetween(2.2, 2.6);
    }

    @Test
    void aShadowBandInsideTheRowLeavesBothEndsLit() {
        double[] d = {48, 49, 47, 48, 49, 47, 48, 20, 21, 19, 20, 21, 20, 21, 47, 48, 47};
        ShadowStep s = new ShadowStep();
        s.find(rows(d, d.clone()), 17);
        assertThat(s.stepped(0)).isTrue();
        assertThat(s.litLeft(0) && s.litRight(0)).isTrue();
        assertThat(s.litAt(0, 16)).isTrue();
        assertThat(s.litAt(0, 10)).isFalse();
    }

    @Test
    void aLampsBumpIsNoShadowEdge() {
        // A spot lifting the dark print near the row's end (highlight-cells, dark marker): it rises and falls.
        double[] bumpAtEnd = {43, 41, 42, 42, 42, 44, 41, 42, 49, 58, 66, 68, 58};
        // A spot in the middle of the row.
        double[] bump = {42, 42, 43, 42, 48, 60, 75, 80, 74, 61, 49, 43, 42};
        ShadowStep s = new ShadowStep();
        s.find(rows(bumpAtEnd, bump), 13);
        assertThat(s.stepped(0)).isFalse();
        assertThat(s.stepped(1)).isFalse();
        assertThat(s.litRow()).isEqualTo(-1);
    }

    @Test
    void anEdgeAlongTheMarkerBetweenItsRowsLightsOneRow() {
        double[] lit = {45, 45, 48, 46, 46, 45, 47, 47, 48, 47, 48, 47, 47, 48, 52, 51, 48};
        double[] shade = {30, 33, 31, 32, 31, 32, 31, 32, 31, 33, 32, 32, 33, 31, 31, 33, 33};
        ShadowStep s = new ShadowStep();
        s.find(rows(shade, lit), 17);
        assertThat(s.litRow()).isEqualTo(1);
        assertThat(s.rowsRatio()).isBetween(1.4, 1.6);
    }
}

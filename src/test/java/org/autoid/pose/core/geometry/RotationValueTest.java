package org.autoid.pose.core.geometry;

import org.junit.jupiter.api.Test;

import static org.assertj.core.api.Assertions.assertThat;

/** Rotation is a record over a double[]: equality must compare entries, and the array must not leak. */
class RotationValueTest {
    @Test
    void equalRotationsAreEqualAndPosesToo() {
        BoxDimensions box = BoxDimensions.of(0.1, 0.05, 0.05);
        Pose a = Pose.resting(box, Side.LEFT, 0.1, 0.2, 33), b = Pose.resting(box, Side.LEFT, 0.1, 0.2, 33);
        assertThat(a.rotation()).isEqualTo(b.rotation()).hasSameHashCodeAs(b.rotation());
        assertThat(a).isEqualTo(b);
        assertThat(Pose.resting(box, Side.LEFT, 0.1, 0.2, 34).rotation()).isNotEqualTo(a.rotation());
    }

    @Test
    void entriesCannotBeMutatedThroughTheAccessor() {
        Rotation r = Pose.resting(BoxDimensions.of(0.1, 0.05, 0.05), Side.TOP, 0, 0, 0).rotation();
        r.m()[0] = 42;
        assertThat(r.get(0, 0)).isEqualTo(1.0);
    }
}

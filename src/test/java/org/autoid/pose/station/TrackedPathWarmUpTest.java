package org.autoid.pose.station;

import org.autoid.pose.core.vision.DetectorConfig;
import org.junit.jupiter.api.Test;

import static org.assertj.core.api.Assertions.assertThat;

/**
 * The warm-up must run what a tracked frame runs (issue 16): if its rendered marker were not followed, it would compile
 * the whole-frame search instead and the station's first minutes of tracked frames would stay slow.
 */
class TrackedPathWarmUpTest {
    @Test
    void itsFramesAreFollowedLikeATrackedBox() {
        int frames = 300;
        int followed = TrackedPathWarmUp.run(DetectorConfig.defaults(), frames);
        // The first frame is searched whole; at each turn back (every 48 frames) the last position is tried and holds.
        assertThat(followed).as("warm-up frames the follower gave the marker on").isGreaterThanOrEqualTo(frames - 10);
    }
}

package org.autoid.pose.core.track;

import org.junit.jupiter.api.Test;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;

import static org.assertj.core.api.Assertions.assertThat;

/**
 * The station's read on sight (issue 13, docs/station.md): when the binder awaits a read — a track appeared after
 * the last read, a binding is held — the reader is read at once instead of at the next poll. A box put down just as
 * a poll is made has its tag read by that poll but its marker first seen after it; without a read on sight it waits
 * for the next poll (about 8 frames), with one it is bound as its track is born. Played at every frame offset across
 * a poll, so one of them falls just after it.
 */
class ReadOnSightTest {
    private static List<NoSwapProperties.Action> putDownAfter(double s) {
        return List.of(new NoSwapProperties.Wait(s), new NoSwapProperties.Arrive(0, 0, 0), new NoSwapProperties.Wait(2));
    }

    @Test
    void aBoxSeenJustAfterThePollThatReadItsTagIsBoundWithinThreeFramesOfThatRead() {
        List<Integer> with = new ArrayList<>(), without = new ArrayList<>();
        for (int k = 0; k < 9; k++) {
            for (boolean onSight : new boolean[] {false, true}) {
                Referee ref = NoSwapProperties.run(putDownAfter(0.2 + k / 30.0), AntennaZones.NONE, 0, 3, BinderConfig.STATION, onSight);
                assertThat(ref.swapLog).isEmpty();
                assertThat(ref.bindLatencyFrames).as("bound once, offset %d", k).hasSize(1);
                (onSight ? with : without).add(ref.bindLatencyFrames.get(0));
                // a read on sight is asked for only while something awaits one: a bound box standing still asks for none
                if (onSight) assertThat(ref.world.extraReads).as("extra reads, offset %d", k).isBetween(0, 2);
                else assertThat(ref.world.extraReads).isZero();
            }
        }
        assertThat(Collections.max(without)).as("without a read on sight some offset waits a poll").isGreaterThanOrEqualTo(7);
        assertThat(Collections.max(with)).as("frames from the read to the binding, every offset").isLessThanOrEqualTo(3);
    }

    @Test
    void aHandOverABoundBoxIsHeldOnlyUntilTheReadOnSight() {
        // box 0 bound, then hidden by a hand for 0.5 s at every offset across a poll: its re-acquired track is held until
        // a read after the re-acquisition; with a read on sight that read comes within a few frames, not a poll later
        long heldWithout = 0, heldWith = 0;
        for (int k = 0; k < 9; k++) {
            List<NoSwapProperties.Action> s = List.of(new NoSwapProperties.Arrive(0, 0, 0), new NoSwapProperties.Wait(1.5 + k / 30.0),
                    new NoSwapProperties.Occlude(0, 0.5), new NoSwapProperties.Wait(1.5));
            for (boolean onSight : new boolean[] {false, true}) {
                Referee ref = NoSwapProperties.run(s, AntennaZones.NONE, 0, 5, BinderConfig.STATION, onSight);
                assertThat(ref.swapLog).isEmpty();
                long held = ref.visibleBound - ref.correct;
                if (onSight) heldWith += held;
                else heldWithout += held;
            }
        }
        assertThat(heldWithout).as("frames held without a read on sight").isPositive();
        assertThat(heldWith).as("frames held with one").isLessThan(heldWithout / 2);
    }
}

package org.autoid.pose.core.track;

import org.junit.jupiter.api.Test;

import java.util.ArrayList;
import java.util.List;

import static org.assertj.core.api.Assertions.assertThat;

/**
 * The two waits that cost the several-box bench its last frames (docs/station.md "Binder"), each
 * against the situation it is there for: a box whose tag has not been read yet shows its marker
 * where a rule would otherwise bind at once. Each case is played at every frame offset across one
 * poll so that one of them falls just after a read; none may give a pose under another box's EPC.
 */
class UnreadBoxTest {
    /**
     * Box 0 is read while a hand still hides its marker; box 1 is put down, in view, just after
     * that read. Box 1's track is the only unbound fitting track, born within the arrival window of
     * box 0's tag: binding it before a read covers it would give box 1's marker box 0's EPC.
     */
    @Test
    void aTrackBornAfterTheArrivalsReadIsNotBoundBeforeAReadCoversIt() {
        for (int k = 0; k < 9; k++) {
            List<NoSwapProperties.Action> s = new ArrayList<>();
            s.add(new NoSwapProperties.Wait(0.1 + k / 30.0));
            s.add(new NoSwapProperties.Arrive(0, -0.08, 0));
            s.add(new NoSwapProperties.Occlude(0, 1.0));
            for (int j = 0; j < 9; j++) {
                List<NoSwapProperties.Action> run = new ArrayList<>(s);
                run.add(new NoSwapProperties.Wait(j / 30.0));
                run.add(new NoSwapProperties.Arrive(1, 0.15, 0));
                run.add(new NoSwapProperties.Wait(3));
                Referee ref = NoSwapProperties.run(run, AntennaZones.NONE, 0, 7);
                assertThat(ref.swapLog).as("script %s", run).isEmpty();
            }
        }
    }

    /**
     * Box 0, bound, moves and is hidden by a hand (slowed under it); box 1 is put down, in view,
     * inside the grown gate of box 0's lost track (ahead along its old motion) but clear of box 0.
     * The lost track re-acquires box 1's marker, the only one in its gate: only the next read,
     * which brings box 1's tag, tells it from box 0 — the pose is held until then.
     */
    @Test
    void aReacquiredTrackIsHeldUntilAReadAfterTheReacquisition() {
        int reacquired = 0;
        for (int k = 0; k < 9; k++)
            for (int j = 0; j < 12; j++) {
                List<NoSwapProperties.Action> run = new ArrayList<>();
                run.add(new NoSwapProperties.Arrive(0, -0.11, 0));
                run.add(new NoSwapProperties.Wait(1.5 + k / 30.0));
                run.add(new NoSwapProperties.Move(0, 0, 0.15, 3));
                run.add(new NoSwapProperties.Wait(0.5));
                run.add(new NoSwapProperties.Occlude(0, 1.5));
                run.add(new NoSwapProperties.Wait(0.3 + j / 30.0));
                run.add(new NoSwapProperties.Arrive(1, 0.085 + 0.005 * (k % 3), 0));
                run.add(new NoSwapProperties.Wait(3));
                Referee ref = NoSwapProperties.run(run, AntennaZones.NONE, 0, 11);
                assertThat(ref.swapLog).as("script %s", run).isEmpty();
                if (ref.events.stream().anyMatch(e -> e.reason().contains("re-acquired"))) reacquired++;
            }
        // the situation must arise: some runs re-acquire box 0's track with box 1's marker
        assertThat(reacquired).isPositive();
    }

    /**
     * NoSwapProperties' shrunk case (1000 tries): box 3, bound by module, jumps away (the world lets a
     * departed box re-arrive at once) and box 4 is put down hidden where box 3 was. When box 4's
     * marker shows, box 3's lost track re-acquires it; box 4's tag (read meanwhile) must not go to
     * box 3's new track by zone in that same frame on the strength of a binding now in doubt.
     */
    @Test
    void aTagThatArrivedDuringALossIsNotGivenAwayInTheFrameOfTheReacquisition() {
        List<NoSwapProperties.Action> run = new ArrayList<>(List.of(new NoSwapProperties.Arrive(3, 0, 0), new NoSwapProperties.Wait(0.24),
                new NoSwapProperties.Depart(3), new NoSwapProperties.Occlude(4, 0.63), new NoSwapProperties.Arrive(3, -0.12, -0.01),
                new NoSwapProperties.Arrive(4, 0.02, -0.03)));
        Referee ref = NoSwapProperties.run(run, NoSwapProperties.TWO_ZONES, 0.07, -7392);
        assertThat(ref.swapLog).isEmpty();
        // the situation arose: box 3's binding was undone when its track re-acquired box 4's marker
        assertThat(ref.events).anyMatch(e -> e.kind() == BindingEvent.Kind.UNBOUND && e.reason().contains("arrived after track"));
    }

    /**
     * NoSwapProperties' shrunk case (3000 tries, reads on sight): box 0 is read in zone 1 while a hand hides it; box 1,
     * 0.5 mm outside zone 1 (read by no antenna), is seen 0.5 mm inside it. Taken as inside, box 1's marker was "where
     * box 0's tag was read" and the only track that fits: it got box 0's EPC. A track must be {@link AntennaZones#EDGE_M}
     * inside a zone to count as read there.
     */
    @Test
    void aBoxOnAZonesEdgeIsNotTakenForTheHiddenBoxItsAntennaRead() {
        for (double hidden : new double[] {0.11, 0.6})
            for (boolean onSight : new boolean[] {false, true})
                for (long seed = 600; seed < 620; seed++) {
                    List<NoSwapProperties.Action> run = List.of(new NoSwapProperties.Arrive(0, 0, 0), new NoSwapProperties.Arrive(1, -0.02, 0.11),
                            new NoSwapProperties.Occlude(0, hidden));
                    Referee ref = NoSwapProperties.run(run, NoSwapProperties.TWO_ZONES, 0, seed, BinderConfig.STATION, onSight);
                    assertThat(ref.swapLog).as("hidden %.2f s, read on sight %s, seed %d", hidden, onSight, seed).isEmpty();
                }
    }
}

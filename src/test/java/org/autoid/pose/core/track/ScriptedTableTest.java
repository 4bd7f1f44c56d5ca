package org.autoid.pose.core.track;

import org.autoid.pose.core.sim.TableScript;
import org.junit.jupiter.api.Test;

import java.util.ArrayList;
import java.util.List;

import static org.assertj.core.api.Assertions.assertThat;

/**
 * Issue 13's target at the level of markers and reads: 4 identical boxes arriving 1.5 s apart, then
 * moved on crossing paths with 1 s occlusions by a hand, then leaving; repeated for more than
 * 10 000 box-frames at 30 frames/s. No swap; nearly every visible box-frame correct once bound;
 * bound within 3 frames of the arrival's read.
 */
class ScriptedTableTest {
    static List<TableWorld.Box> boxes(TableScript script, double t) {
        List<TableWorld.Box> out = new ArrayList<>();
        for (TableScript.BoxState s : script.at(t)) {
            TableScript.Actor a = script.actors().get(s.index());
            out.add(new TableWorld.Box(s.index(), a.epcHex(), a.box(), s.present(), s.side().number, s.x(), s.y(), s.yawDeg(), s.occluded()));
        }
        return out;
    }

    @Test
    void fourIdenticalBoxesNoSwapInTenThousandBoxFrames() {
        TableScript script = TableScript.demo(TableScript.Options.of(4, true), 0.55);
        assertThat(script.moving()).isTrue();
        TableWorld world = new TableWorld(AntennaZones.NONE, 0.0005, 7);
        Referee ref = new Referee(TrackerConfig.DEFAULT, BinderConfig.DEFAULT, AntennaZones.NONE);
        double fps = 30;
        for (int i = 0; ref.boxFrames < 12_000 || i < 3 * script.cycleS() * fps; i++) {
            double t = i / fps;
            ref.play(world.step(t, boxes(script, t), 0.0));
        }
        System.out.printf(java.util.Locale.ROOT, "4 identical boxes: %d box-frames, %d visible, %d bound, %d correct, %d ambiguous, %d swaps, latency %s%n",
                ref.boxFrames, ref.visibleBoxFrames, ref.visibleBound, ref.correct, ref.ambiguous, ref.swaps, ref.bindLatencyFrames);
        assertThat(ref.swapLog).isEmpty();
        assertThat(ref.boxFrames).isGreaterThanOrEqualTo(10_000);
        assertThat(ref.visibleBound).isGreaterThan(ref.visibleBoxFrames * 9 / 10);
        assertThat((double) ref.correct / ref.visibleBound).isGreaterThanOrEqualTo(0.99);
        assertThat(ref.bindLatencyFrames).isNotEmpty().allSatisfy(n -> assertThat(n).isLessThanOrEqualTo(3));
        assertThat(ref.events).anySatisfy(e -> assertThat(e.rule()).isEqualTo(BindingRule.ARRIVAL));
    }
}

package org.autoid.pose.station;

import org.autoid.pose.adapter.camera.SimulatedTableCamera;
import org.autoid.pose.adapter.image.Jpeg;
import org.autoid.pose.core.sim.SceneSpec;
import org.autoid.pose.core.sim.TableScript;
import org.autoid.pose.core.vision.DetectorConfig;
import org.autoid.pose.core.vision.image.RgbU8;
import org.autoid.pose.core.vision.region.ChangeDetector;
import org.autoid.pose.core.vision.region.RegionSearch;
import org.junit.jupiter.api.Test;

import static org.assertj.core.api.Assertions.assertThat;

/**
 * The change detector on the bench's own frames (the 4-box demo script, 320×240, noise σ 2, JPEG q95): every box
 * that comes onto the table beside tracked ones is a change in the frame it appears in, and tracked boxes moving on
 * their figure-eight are not (else every moving frame would be searched whole).
 */
class TableChangeTest {
    private static final SceneSpec SCENE = SimulatedStation.scene(320, 240, 2);
    private static final TableScript SCRIPT = TableScript.demo(TableScript.Options.of(4, true), SCENE.camera().heightM());

    private static RgbU8 frame(int i) throws Exception {
        return Jpeg.decode(Jpeg.encode(SimulatedTableCamera.render(SCENE.toBuilder().seed(i + 1).build(), SCRIPT, i / 30.0).image(), 95));
    }

    @Test
    void everyArrivalIsAChangeInTheFrameItAppearsIn() throws Exception {
        for (int b = 1; b < SCRIPT.actors().size(); b++) {
            int first = (int) Math.ceil(SCRIPT.actors().get(b).arriveS() * 30 - 1e-9);
            RegionSearch rs = new RegionSearch(DetectorConfig.defaults(), Integer.MAX_VALUE);
            ChangeDetector cd = ChangeDetector.interleaved();
            // the boxes already there, tracked over two frames before the new one appears
            for (int i = first - 2; i < first; i++) {
                cd.changedOutside(frame(i), rs.expected());
                rs.detect(frame(i));
            }
            assertThat(rs.expected()).as("box %d's predecessors tracked", b).hasSize(b);
            assertThat(cd.changedOutside(frame(first), rs.expected())).as("box %d appears in frame %d", b, first).isTrue();
            assertThat(cd.changedCells()).as("box %d: changed cells in one row set", b).isGreaterThanOrEqualTo(2 * ChangeDetector.DEFAULT_MIN_CELLS);
        }
    }

    @Test
    void trackedBoxesMovingAreNoChange() throws Exception {
        // two seconds of the dance, no hand over any box (the first hand comes 1.5 s after the dance starts)
        double dance = SCRIPT.actors().stream().mapToDouble(TableScript.Actor::arriveS).max().orElseThrow() + 1.0;
        int from = (int) Math.ceil((dance + 2.8) * 30), to = from + 60;
        assertThat(SCRIPT.handsAt(from / 30.0)).isEmpty();
        RegionSearch rs = new RegionSearch(DetectorConfig.defaults(), Integer.MAX_VALUE);
        ChangeDetector cd = ChangeDetector.interleaved();
        int changes = 0;
        for (int i = from; i < to; i++) {
            RgbU8 f = frame(i);
            boolean changed = cd.changedOutside(f, rs.expected());
            if (i > from && SCRIPT.handsAt(i / 30.0).isEmpty() && changed) changes++;
            if (changed) rs.searchWholeFrameNext();
            rs.detect(f);
        }
        assertThat(SCRIPT.moving()).isTrue();
        assertThat(changes).as("moving frames counted as a change").isLessThanOrEqualTo(2);
    }
}

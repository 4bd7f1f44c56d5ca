package org.autoid.pose.adapter.camera;

import org.autoid.pose.core.sim.SceneSpec;
import org.autoid.pose.core.sim.TableScript;
import org.autoid.pose.core.vision.MarkerDetector;
import org.autoid.pose.core.vision.MarkerObservation;
import org.autoid.pose.station.SimulatedStation;
import org.junit.jupiter.api.Test;

import java.util.List;

import static org.assertj.core.api.Assertions.assertThat;

/** Several boxes in one render, a hand over one of them: the detector sees each uncovered marker where its truth says. */
class SimulatedTableCameraTest {
    @Test
    void fourBoxesAndAHandRenderedWithTruthPerBox() {
        TableScript script = TableScript.demo(TableScript.Options.of(4, true), 0.55);
        SceneSpec base = SimulatedStation.scene(640, 480, 0);
        // find a moment in the dance with all four on the table and the hand over one
        double t = -1;
        for (double s = 0; s < script.cycleS(); s += 0.1) {
            var st = script.at(s);
            if (st.stream().allMatch(TableScript.BoxState::present) && st.stream().filter(TableScript.BoxState::occluded).count() == 1) { t = s + 0.2; break; }
        }
        assertThat(t).isPositive();
        SimulatedTableCamera.Rendered r = SimulatedTableCamera.render(base, script, t);
        List<MarkerObservation> ms = new MarkerDetector().detect(r.image()).markers();
        long visible = r.boxes().stream().filter(b -> b.present() && !b.occluded()).count();
        assertThat(visible).isEqualTo(3);
        assertThat(ms).hasSize(3);
        for (SimulatedTableCamera.BoxTruth b : r.boxes()) {
            if (!b.present()) continue;
            boolean seen = ms.stream().anyMatch(m -> Math.hypot(m.u() - b.truth().centreU(), m.v() - b.truth().centreV()) < 1.5);
            assertThat(seen).as("box %d (occluded %s)", b.index(), b.occluded()).isEqualTo(!b.occluded());
        }
    }
}

package org.autoid.pose.station;

import org.autoid.pose.adapter.camera.SimulatedTableCamera;
import org.autoid.pose.adapter.reader.BriReader;
import org.autoid.pose.adapter.reader.BriReaderConfig;
import org.autoid.pose.adapter.reader.sim.BriSimulator;
import org.autoid.pose.adapter.reader.sim.SimTag;
import org.autoid.pose.core.geometry.CameraParams;
import org.autoid.pose.core.sim.SceneSpec;
import org.autoid.pose.core.sim.TableScene;
import org.autoid.pose.core.sim.TableScript;
import org.autoid.pose.core.track.AntennaZones;
import org.autoid.pose.core.track.Zone;

import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;

/**
 * Several boxes on one simulated table (issue 13, point 6): a {@link SimulatedTableCamera} renders
 * the {@link TableScript} and an in-process {@link BriSimulator} with 1–4 antennas reads each
 * box's tag on every antenna whose zone holds the box (all boxes on antenna 1 when there are no
 * zones), re-checked at every rendered frame. The reader's fault options apply as usual
 * ({@link #simulator()}{@code .faults()}).
 */
public final class SimulatedTable implements AutoCloseable {
    private final BriSimulator simulator = new BriSimulator();
    private final SimulatedTableCamera camera;
    private final AntennaZones zones;
    private List<SimTag> last = List.of();

    public SimulatedTable(SceneSpec scene, TableScene script, AntennaZones zones, double fps) {
        this.zones = zones;
        this.camera = new SimulatedTableCamera(scene, script, fps);
        camera.addStateListener(this::sync);
        sync(script.at(0));
    }

    /**
     * Zones for {@code antennas} antennas over the paper rig's view of the table (about x -0.15..0.25,
     * y -0.15..0.15 m): none for one antenna (it reads the whole table), else side-by-side strips
     * along x, one per antenna.
     */
    public static AntennaZones defaultZones(int antennas) {
        if (antennas < 1 || antennas > 4) throw new IllegalArgumentException("--antennas must be 1..4, was " + antennas);
        if (antennas == 1) return AntennaZones.NONE;
        Map<Integer, Zone> z = new TreeMap<>();
        double x0 = -0.15, x1 = 0.25, w = (x1 - x0) / antennas;
        for (int a = 0; a < antennas; a++) {
            double l = x0 + a * w, r = l + w;
            z.put(a + 1, new Zone.Polygon(List.of(new double[] {l, -0.15}, new double[] {r, -0.15}, new double[] {r, 0.15}, new double[] {l, 0.15})));
        }
        return new AntennaZones(z);
    }

    public SimulatedTableCamera camera() {
        return camera;
    }

    public CameraParams cameraParams() {
        return camera.baseScene().camera();
    }

    public BriSimulator simulator() {
        return simulator;
    }

    public AntennaZones zones() {
        return zones;
    }

    /** The antennas the reader should ask for: 1, or those with zones. */
    public List<Integer> antennas() {
        return zones.isEmpty() ? List.of(1) : List.copyOf(zones.zones().keySet());
    }

    /** A reader talking to the simulator in process, asking for every antenna with a zone. */
    public BriReader newInProcessReader() {
        return simulator.newInProcessReader(BriReaderConfig.defaults().withAntennas(antennas()).withReplyTimeout(Duration.ofMillis(500))
                .withBackoff(Duration.ofMillis(50), Duration.ofMillis(500)));
    }

    /** Tags per the boxes' states: each present box on every antenna whose zone holds it. */
    public synchronized void sync(List<TableScript.BoxState> states) {
        List<SimTag> tags = new ArrayList<>();
        for (TableScript.BoxState b : states) {
            if (!b.present()) continue;
            String epc = camera.script().actors().get(b.index()).epcHex();
            if (zones.isEmpty()) tags.add(SimTag.of(epc, 1));
            else for (int a : zones.antennasAt(b.x(), b.y())) tags.add(SimTag.of(epc, a));
        }
        if (tags.equals(last)) return;
        last = tags;
        simulator.setTags(tags);
    }

    @Override
    public void close() {
        camera.close();
        simulator.close();
    }
}

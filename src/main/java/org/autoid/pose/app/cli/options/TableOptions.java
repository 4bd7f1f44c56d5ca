package org.autoid.pose.app.cli.options;

import org.autoid.pose.adapter.files.AntennaZonesFile;
import org.autoid.pose.core.sim.TableScript;
import org.autoid.pose.core.track.AntennaZones;
import org.autoid.pose.station.SimulatedTable;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;

import java.io.IOException;
import java.nio.file.Path;

/**
 * Several boxes on the table (issue 13): {@code --antenna-zones FILE} for any station, and for the
 * simulated camera {@code --boxes N [--same-class] [--antennas N]}.
 */
public final class TableOptions {
    @Spec(Spec.Target.MIXEE) CommandSpec mixee;

    @Option(names = "--antenna-zones", paramLabel = "FILE",
            description = "JSON: antenna id -> zone of the table it covers (circle or polygon, metres); binds identical boxes by zone.")
    Path zonesFile;

    private Integer boxes;
    private Integer antennas;

    @Option(names = "--same-class", description = "--boxes: all boxes the same product (same PML, same module).")
    boolean sameClass;

    @Option(names = "--boxes", paramLabel = "N", description = "Simulated table with N boxes (1..8) arriving, crossing, hidden by a hand, leaving.")
    void boxes(Integer n) {
        if (n != null && (n < 1 || n > 8)) throw UsageErrors.of(mixee, "--boxes must be 1..8, was " + n);
        boxes = n;
    }

    @Option(names = "--antennas", paramLabel = "N", description = "--boxes: the simulated reader's antennas (1..4), each reading its strip of the table.")
    void antennas(Integer n) {
        if (n != null && (n < 1 || n > 4)) throw UsageErrors.of(mixee, "--antennas must be 1..4, was " + n);
        antennas = n;
    }

    /** The number of simulated boxes, or null for the single-box rig. */
    public Integer boxes() {
        return boxes;
    }

    public boolean sameClass() {
        return sameClass;
    }

    /** The demo script's settings for {@code --boxes}. */
    public TableScript.Options script() {
        return TableScript.Options.of(boxes == null ? 1 : boxes, sameClass);
    }

    /** The zones: {@code --antenna-zones FILE}, else for {@code --boxes} the default strips of {@code --antennas}, else none. */
    public AntennaZones zones() {
        if (zonesFile != null) {
            try {
                return AntennaZonesFile.read(zonesFile);
            } catch (IOException e) {
                throw UsageErrors.of(mixee, "--antenna-zones: " + e.getMessage());
            }
        }
        if (boxes != null) return SimulatedTable.defaultZones(antennas == null ? 1 : antennas);
        return AntennaZones.NONE;
    }

    /** Checks the combination once the camera is known. */
    public void check(boolean simulatedCamera) {
        if (boxes != null && !simulatedCamera) throw UsageErrors.of(mixee, "--boxes is for the simulated camera (--sim), not a real one");
        if (boxes == null && (sameClass || antennas != null)) throw UsageErrors.of(mixee, "--same-class and --antennas go with --boxes N");
    }
}

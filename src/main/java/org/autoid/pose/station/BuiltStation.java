package org.autoid.pose.station;

import java.util.Optional;

/**
 * A {@link Station} made by a {@link StationBuilder} with everything the builder opened for it.
 * {@link #close()} stops the station and closes its source, its reader and the rest.
 */
public final class BuiltStation implements AutoCloseable {
    private final Station station;
    private final SimulatedStation simulated;
    private final Owned owned;
    private SimulatedTable table; // issue 13: the simulated table, when the camera is CameraChoice.SimulatedTableRig

    BuiltStation(Station station, SimulatedStation simulated, Owned owned) {
        this.station = station;
        this.simulated = simulated;
        this.owned = owned;
    }

    public Station station() {
        return station;
    }

    public StationConfig config() {
        return station.config();
    }

    /** The simulated rig, when the camera is {@link CameraChoice.SimulatedRig} (to move its box, or read its ground truth). */
    public Optional<SimulatedStation> simulated() {
        return Optional.ofNullable(simulated);
    }

    /** The simulated table, when the camera is {@link CameraChoice.SimulatedTableRig} (to read its truth per box and its zones). */
    public Optional<SimulatedTable> table() {
        return Optional.ofNullable(table);
    }

    BuiltStation withTable(SimulatedTable t) {
        this.table = t;
        return this;
    }

    /**
     * Stops the station (which closes its source and reader once started), closes the source and
     * the reader also when it never started (their close is idempotent), then what the builder
     * opened besides. Idempotent.
     */
    @Override
    public void close() {
        station.stop();
        config().source().close();
        config().reader().close();
        owned.close();
    }
}

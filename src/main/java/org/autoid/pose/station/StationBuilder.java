package org.autoid.pose.station;

import org.autoid.pose.adapter.camera.FrameSource;
import org.autoid.pose.adapter.camera.FrameSourceException;
import org.autoid.pose.adapter.ons.OnsResolver;
import org.autoid.pose.adapter.reader.TagReader;
import org.autoid.pose.core.geometry.CameraParams;

import java.io.IOException;
import java.util.Objects;
import java.util.function.Consumer;

/**
 * The one way to assemble a {@link Station} from typed choices: a camera, a reader and an ONS.
 * The command line and the window both build their stations here. What it opens belongs to the
 * {@link BuiltStation} it returns and is closed with it; when building fails, everything opened
 * so far is closed before the exception leaves.
 *
 * <pre>
 * try (BuiltStation b = new StationBuilder(CameraChoice.simulatedRig(320, 240, 15))
 *         .reader(ReaderChoice.tcp("192.168.1.50")).ons(OnsChoice.dns("127.0.0.1:5353")).build()) {
 *     b.station().addListener(...);
 *     b.station().start();
 * }
 * </pre>
 */
public final class StationBuilder {
    private final CameraChoice camera;
    private ReaderChoice reader = ReaderChoice.simulator();
    private OnsChoice ons = OnsChoice.embedded();
    private CameraParams cameraParams;
    private Consumer<StationConfig.Builder> settings = b -> { };
    private java.util.function.UnaryOperator<FrameSource> frames = java.util.function.UnaryOperator.identity();

    public StationBuilder(CameraChoice camera) {
        this.camera = Objects.requireNonNull(camera, "camera");
    }

    /** The reader (default: the simulator with the sample box's tag). */
    public StationBuilder reader(ReaderChoice r) {
        reader = Objects.requireNonNull(r, "reader");
        return this;
    }

    /** The ONS (default: the table embedded in the jar). */
    public StationBuilder ons(OnsChoice o) {
        ons = Objects.requireNonNull(o, "ons");
        return this;
    }

    /**
     * The camera parameters poses are solved with (geometry.md). Default for the simulated rig:
     * the camera it renders through; every other source needs them.
     */
    public StationBuilder cameraParams(CameraParams p) {
        cameraParams = p;
        return this;
    }

    /** Further station settings (model, timeouts, poll period, ...), applied in order after the choices. */
    public StationBuilder settings(Consumer<StationConfig.Builder> s) {
        settings = settings.andThen(Objects.requireNonNull(s, "settings"));
        return this;
    }

    /** Wraps the opened camera before the station reads it (the window's pause and step, {@code FrameGate}). */
    public StationBuilder frames(java.util.function.UnaryOperator<FrameSource> wrap) {
        frames = Objects.requireNonNull(wrap, "frames");
        return this;
    }

    public CameraChoice camera() { return camera; }
    public ReaderChoice reader() { return reader; }
    public OnsChoice ons() { return ons; }

    /**
     * Opens the camera, then the reader, then the ONS, and makes the (not yet started) station.
     *
     * @throws IOException              a folder of frames that cannot be read
     * @throws FrameSourceException     a camera device that cannot be opened
     * @throws IllegalArgumentException a bad reader address, ONS server or root
     * @throws java.io.UncheckedIOException an ONS table file that cannot be read
     */
    public BuiltStation build() throws IOException, FrameSourceException {
        Owned owned = new Owned();
        FrameSource src = null;
        TagReader tr = null;
        try {
            SimulatedStation sim = null;
            SimulatedTable simTable = null;
            TagReader tableReader = null;
            org.autoid.pose.core.track.AntennaZones tableZones = org.autoid.pose.core.track.AntennaZones.NONE;
            CameraParams solveWith = cameraParams;
            if (camera instanceof CameraChoice.SimulatedRig rig) {
                String epc = reader instanceof ReaderChoice.Simulator s ? s.epcHex() : SimulatedStation.SAMPLE_EPC_HEX;
                sim = owned.add(rig.station(epc));
                src = sim.camera();
                if (solveWith == null) solveWith = sim.cameraParams();
            } else if (camera instanceof CameraChoice.TableRig rig) { // issue 13: several boxes (scripted or placed by hand), 1-4 antennas
                SimulatedTable table = owned.add(rig.table());
                simTable = table;
                src = table.camera();
                if (solveWith == null) solveWith = table.cameraParams();
                if (reader instanceof ReaderChoice.Simulator) tableReader = table.newInProcessReader();
                tableZones = table.zones();
            } else {
                if (solveWith == null) throw new IllegalStateException("camera parameters are needed for " + camera);
                src = camera.open(owned);
            }
            src = frames.apply(src);
            // The simulated reader on the simulated rig reads the rig's scene; anywhere else it has its tag always in the field.
            tr = tableReader != null ? tableReader
                    : sim != null && reader instanceof ReaderChoice.Simulator ? sim.newInProcessReader() : reader.open(owned);
            OnsResolver resolver = ons.open();
            StationConfig.Builder b = StationConfig.builder(src, tr, solveWith).ons(resolver).antennaZones(tableZones);
            settings.accept(b);
            return new BuiltStation(new Station(b.build()), sim, owned).withTable(simTable);
        } catch (IOException | FrameSourceException | RuntimeException e) {
            if (tr != null) tr.close();
            if (src != null) src.close();
            owned.close();
            throw e;
        }
    }
}

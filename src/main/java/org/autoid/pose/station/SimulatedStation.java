package org.autoid.pose.station;

import org.autoid.pose.adapter.camera.SimulatedCamera;
import org.autoid.pose.adapter.camera.SimulatedCamera.Placement;
import org.autoid.pose.adapter.reader.BriReader;
import org.autoid.pose.adapter.reader.BriReaderConfig;
import org.autoid.pose.adapter.reader.sim.BriSimulator;
import org.autoid.pose.adapter.reader.sim.SimTag;
import org.autoid.pose.core.autoid.Epc;
import org.autoid.pose.core.geometry.CameraParams;
import org.autoid.pose.core.geometry.Side;
import org.autoid.pose.core.sim.SceneSpec;
import org.autoid.pose.core.sim.SceneSuites;

import java.time.Duration;
import java.util.List;
import java.util.Objects;
import java.util.function.DoubleFunction;

/**
 * One simulated scene shared by a simulated camera and a simulated BRI reader: the reader
 * reports the box's EPC while the box is inside the {@link AntennaField} (checked at every
 * frame the camera renders and at every placement), and nothing otherwise. The box is moved
 * with {@link #place} or {@link #animate} from any thread.
 *
 * <pre>
 * SimulatedStation sim = SimulatedStation.paperRig(320, 240, 15);
 * Station st = new Station(StationConfig.builder(sim.camera(), sim.newInProcessReader(), sim.cameraParams()).build());
 * sim.place(Placement.at(Side.TOP, 0.05, 0.02, 30));
 * </pre>
 */
public final class SimulatedStation implements AutoCloseable {
    /** The sample box's EPC (GID-96 urn:epc:id:gid:95100000.12345.1), mapped to the embedded box.pml. */
    public static final String SAMPLE_EPC_HEX = Epc.parse("urn:epc:id:gid:95100000.12345.1").toHex();

    private final BriSimulator simulator = new BriSimulator();
    private final SimulatedCamera camera;
    private final AntennaField field;
    private final String epcHex;
    private Boolean inField;

    public SimulatedStation(SceneSpec scene, double fps, AntennaField field, String epcHex, Placement initial) {
        this.field = Objects.requireNonNull(field);
        this.epcHex = epcHex;
        this.camera = new SimulatedCamera(scene, fps, initial);
        camera.addPlacementListener(this::sync);
        sync(initial);
    }

    /**
     * The paper's rig at {@code width}×{@code height} (square pixels), the sample box (0.10 × 0.05 ×
     * 0.05 m, 5 mm module) with mild realism (blur σ 0.5 px, noise σ 2), the default field, the
     * sample EPC and the default animation.
     */
    public static SimulatedStation paperRig(int width, int height, double fps) {
        SimulatedStation s = new SimulatedStation(scene(width, height, 2), fps, AntennaField.DEFAULT, SAMPLE_EPC_HEX,
                Placement.at(Side.TOP, AntennaField.DEFAULT.x(), 0, 0));
        s.animate(defaultAnimation(AntennaField.DEFAULT));
        return s;
    }

    /** The paper's rig at a size with the sample box; {@code noise} σ in grey levels (0: still frames are reused). */
    public static SceneSpec scene(int width, int height, double noise) {
        CameraParams rig = CameraParams.paperRig();
        CameraParams cam = CameraParams.of(width, height, rig.heightM(), rig.fovXDeg(),
                CameraParams.squarePixelFovY(rig.fovXDeg(), width, height), rig.tiltXDeg(), rig.tiltYDeg(), rig.lensK());
        return SceneSpec.builder().camera(cam).box(SceneSuites.paperBox()).noiseSigma(noise).blurSigma(noise > 0 ? 0.5 : 0)
                .supersampling(2).build();
    }

    /**
     * A 12 s loop: for 9 s the box (side 1 up, then 2, 1, ... each loop) circles inside the field
     * (radius 0.05 m around its centre) turning 40°/s; then for 3 s it is off the table, so the
     * tag departs and {@link NoTagEvent}s follow; then it comes back.
     */
    public static DoubleFunction<Placement> defaultAnimation(AntennaField f) {
        return t -> {
            double cycle = 12, in = 9;
            long loop = (long) Math.floor(t / cycle);
            double u = t - loop * cycle;
            if (u >= in) return Placement.none();
            double a = 2 * Math.PI * u / in;
            Side side = loop % 2 == 0 ? Side.TOP : Side.BOTTOM;
            return Placement.at(side, f.x() + 0.05 * Math.cos(a), f.y() + 0.04 * Math.sin(a), (40 * u) % 360);
        };
    }

    public SimulatedCamera camera() {
        return camera;
    }

    public CameraParams cameraParams() {
        return camera.baseScene().camera();
    }

    public BriSimulator simulator() {
        return simulator;
    }

    public AntennaField field() {
        return field;
    }

    public String epcHex() {
        return epcHex;
    }

    /** A reader talking to the simulator in process (short timeouts and back-off). */
    public BriReader newInProcessReader() {
        return simulator.newInProcessReader(BriReaderConfig.defaults().withReplyTimeout(Duration.ofMillis(500))
                .withBackoff(Duration.ofMillis(50), Duration.ofMillis(500)));
    }

    /** Puts the box somewhere (stops the animation); the reader's field follows at once. */
    public void place(Placement p) {
        camera.setPlacement(p);
    }

    public void animate(DoubleFunction<Placement> f) {
        camera.setAnimation(f);
    }

    private synchronized void sync(Placement p) {
        boolean in = p.present() && field.contains(p.x(), p.y());
        if (inField != null && inField == in) return;
        inField = in;
        simulator.setTags(in ? List.of(SimTag.of(epcHex, 1)) : List.of());
    }

    /** True while the simulator reports the tag. */
    public synchronized boolean tagInField() {
        return inField != null && inField;
    }

    @Override
    public void close() {
        camera.close();
        simulator.close();
    }
}

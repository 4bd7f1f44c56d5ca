package org.autoid.pose.core.vision.region;

import org.autoid.pose.core.geometry.CameraParams;
import org.autoid.pose.core.geometry.Side;
import org.autoid.pose.core.sim.SceneRenderer;
import org.autoid.pose.core.sim.SceneSpec;
import org.autoid.pose.core.sim.SceneSuites;
import org.autoid.pose.core.vision.DetectorConfig;
import org.autoid.pose.core.vision.image.RgbU8;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Fork;
import org.openjdk.jmh.annotations.Measurement;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Param;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.openjdk.jmh.annotations.Warmup;

import java.util.List;
import java.util.concurrent.TimeUnit;

/**
 * The change detector's cost on a tracked frame (issue 13): two rendered frames of the paper rig at the size,
 * the box moved by 3 mm between them (a tracked box at 0.09 m/s, 30 frames/s), the marker's hint from a
 * region search, compared in turn. {@code java -jar target/benchmarks.jar ChangeDetectorBenchmark}.
 */
@State(Scope.Thread)
@BenchmarkMode(Mode.SampleTime)
@OutputTimeUnit(TimeUnit.MICROSECONDS)
@Warmup(iterations = 3, time = 1)
@Measurement(iterations = 5, time = 1)
@Fork(1)
public class ChangeDetectorBenchmark {
    @Param({"640x480", "320x240"}) public String size;
    private RgbU8 a, b;
    private List<SearchHint> hints;
    private final ChangeDetector change = new ChangeDetector();
    private boolean odd;

    @Setup
    public void setUp() {
        String[] wh = size.split("x");
        int w = Integer.parseInt(wh[0]), h = Integer.parseInt(wh[1]);
        CameraParams rig = CameraParams.paperRig();
        CameraParams cam = CameraParams.of(w, h, rig.heightM(), rig.fovXDeg(), CameraParams.squarePixelFovY(rig.fovXDeg(), w, h),
                rig.tiltXDeg(), rig.tiltYDeg(), rig.lensK());
        SceneSpec s = SceneSpec.builder().camera(cam).box(SceneSuites.paperBox()).noiseSigma(2).supersampling(2).build();
        a = SceneRenderer.render(s.toBuilder().resting(Side.TOP, 0.05, 0.0, 30).build()).image();
        b = SceneRenderer.render(s.toBuilder().seed(2).resting(Side.TOP, 0.053, 0.0, 30).build()).image();
        RegionSearch rs = new RegionSearch(DetectorConfig.defaults(), Integer.MAX_VALUE);
        rs.detect(a);
        hints = List.copyOf(rs.expected());
        if (hints.isEmpty()) throw new IllegalStateException("no marker in the benchmark frame");
        change.changedOutside(a, hints);
    }

    @Benchmark
    public boolean trackedFrame() {
        odd = !odd;
        return change.changedOutside(odd ? b : a, hints);
    }
}

package org.autoid.pose.core.vision;

import org.autoid.pose.core.geometry.CameraParams;
import org.autoid.pose.core.sim.SceneRenderer;
import org.autoid.pose.core.sim.SceneSpec;
import org.autoid.pose.core.sim.SceneSuites;
import org.autoid.pose.core.vision.image.GrayU8;
import org.autoid.pose.core.vision.image.RgbU8;
import org.autoid.pose.core.vision.region.RegionSearch;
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

import java.util.SplittableRandom;
import java.util.concurrent.TimeUnit;

/**
 * Each stage of the detector (issue 16) on one rendered frame of the bench's kind (nominal scene,
 * paper rig at the size, marker in view): gray + histogram, coarse gray (the first level's step),
 * threshold, labelling, hole filling, edge fit, cell reading, the whole detection, and a tracked
 * frame (region search around the last marker). {@code -p size=1280x720} for other sizes. Run:
 * {@code mvn -P jmh package -DskipTests && java -jar target/benchmarks.jar}.
 */
@State(Scope.Thread)
// Sample time: the median (p0.50) of single calls, robust on a shared, loaded machine where averages are not.
@BenchmarkMode(Mode.SampleTime)
@OutputTimeUnit(TimeUnit.MICROSECONDS)
@Warmup(iterations = 3, time = 1)
@Measurement(iterations = 5, time = 1)
@Fork(1)
public class DetectorStagesBenchmark {
    @Param({"640x480"}) public String size;
    /** The detector's first coarse level at this size (4 at 640×480 since n16, 2 at 320×240, 6 at 1280×720). */
    private int step;
    private RegionSearch tracked;

    private RgbU8 frame;
    private GrayU8 gray, coarse;
    private final int[] hist = new int[256], scratch = new int[GrayConverter.SCRATCH];
    private final double[] work = new double[ThresholdSelector.WORK];
    private int threshold, marker;
    private final CollectionLabeler labeler = new CollectionLabeler();
    private final PixelCollections pcs = new PixelCollections();
    private final HoleFiller filler = new HoleFiller();
    private final EdgeRefiner refiner = new EdgeRefiner();
    private final SideReader reader = new SideReader();
    private final MarkerDetector detector = new MarkerDetector();
    private FilledBar bar;
    private Homography h;

    @Setup
    public void setUp() {
        String[] wh = size.split("x");
        int w = Integer.parseInt(wh[0]), ht = Integer.parseInt(wh[1]);
        CameraParams rig = CameraParams.paperRig();
        CameraParams cam = CameraParams.of(w, ht, rig.heightM(), rig.fovXDeg(), CameraParams.squarePixelFovY(rig.fovXDeg(), w, ht),
                rig.tiltXDeg(), rig.tiltYDeg(), rig.lensK());
        SceneSpec s = SceneSuites.suite(SceneSuites.NOMINAL, 1, 7).get(0);
        var side = s.pose().sideUp();
        double[] xy = SceneSuites.placeMarkerInFrame(cam, s.box(), side, s.pose().yawDeg(), new SplittableRandom(7));
        frame = SceneRenderer.render(s.toBuilder().camera(cam).resting(side, xy[0], xy[1], s.pose().yawDeg()).build()).image();
        gray = new GrayU8(w, ht);
        step = Math.max(1, MarkerDetector.firstCoarseStep(w, ht));
        coarse = new GrayU8(w / step, ht / step);
        // Tracked frames only: the whole frame once, then the region around the last marker every call.
        tracked = new RegionSearch(DetectorConfig.defaults(), Integer.MAX_VALUE);
        tracked.detect(frame);
        trackedSearch = new RegionSearch(DetectorConfig.defaults(), Integer.MAX_VALUE).following(false);
        trackedSearch.detect(frame);
        GrayConverter.convert(frame, gray, hist);
        threshold = ThresholdSelector.select(hist, work).value();
        DetectionResult r = detector.detect(frame);
        if (!r.found()) throw new IllegalStateException("no marker in the benchmark frame: " + r.rejections());
        MarkerObservation m = r.markers().get(0);
        boolean light = m.polarity() == Polarity.LIGHT;
        labeler.label(gray, light, threshold, null, pcs);
        // The collection under the marker's centre.
        marker = -1;
        double best = Double.MAX_VALUE;
        for (int c = 0; c < pcs.count(); c++) {
            if (pcs.area(c) < 50) continue;
            double d = Math.hypot(pcs.centroidX(c) - m.u(), pcs.centroidY(c) - m.v());
            if (d < best) { best = d; marker = c; }
        }
        bar = filler.fill(pcs, marker);
        EdgeRefiner.Result e = refiner.refine(gray, bar, light);
        h = Homography.fit(MarkerCorners.OUTER, e.corners());
        lightMarker = light;
    }

    private boolean lightMarker;

    @Benchmark public int grayAndHistogram() { GrayConverter.convert(frame, gray, hist); return hist[128]; }

    @Benchmark public int coarseGray() { GrayConverter.convertDecimated(frame, step, coarse, hist, scratch); return hist[128]; }

    @Benchmark public int threshold() { return ThresholdSelector.select(hist, work).value(); }

    @Benchmark public int labelling() { return labeler.label(gray, lightMarker, threshold, null, pcs).count(); }

    @Benchmark public FilledBar holeFilling() { return filler.fill(pcs, marker); }

    @Benchmark public EdgeRefiner.Result edgeFit() { return refiner.refine(gray, bar, lightMarker); }

    /** The edge fit as a first level's candidate runs it (issue 16, p16w): a sparse first pass, the second laid out from it. */
    @Benchmark public EdgeRefiner.Result edgeFitFromCoarse() { return refiner.refineFromCoarse(gray, bar, lightMarker, false); }

    @Benchmark public SideReader.Reading cellReading() { return reader.read(gray, h, 10, lightMarker); }

    @Benchmark public DetectionResult wholeDetection() { return detector.detect(frame); }

    /** A tracked frame of the live station: the last marker followed (MarkerFollower; docs/performance.md). */
    @Benchmark public DetectionResult trackedFrame() { return tracked.detect(frame); }

    /** A tracked frame without the follower: the square around the last marker searched (issue 16's first pass). */
    @Benchmark public DetectionResult trackedFrameSearch() { return trackedSearch.detect(frame); }

    private RegionSearch trackedSearch;
}

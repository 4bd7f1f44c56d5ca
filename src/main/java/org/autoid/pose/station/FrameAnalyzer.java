package org.autoid.pose.station;

import org.autoid.pose.adapter.camera.Frame;
import org.autoid.pose.adapter.reader.TagRead;
import org.autoid.pose.core.autoid.Epc;
import org.autoid.pose.core.autoid.ObjectInfo;
import org.autoid.pose.core.geometry.BoxDimensions;
import org.autoid.pose.core.geometry.CameraModel;
import org.autoid.pose.core.geometry.CameraParams;
import org.autoid.pose.core.geometry.ExactCamera;
import org.autoid.pose.core.geometry.PaperCamera;
import org.autoid.pose.core.geometry.PoseSolver;
import org.autoid.pose.core.pose.BoxMatcher;
import org.autoid.pose.core.pose.FramePose;
import org.autoid.pose.core.pose.PoseFinder;
import org.autoid.pose.core.track.AntennaZones;
import org.autoid.pose.core.track.BinderConfig;
import org.autoid.pose.core.track.FieldTag;
import org.autoid.pose.core.track.TableTracker;
import org.autoid.pose.core.track.TrackerConfig;
import org.autoid.pose.core.vision.DetectionResult;
import org.autoid.pose.core.vision.DetectorConfig;
import org.autoid.pose.core.vision.region.ChangeDetector;
import org.autoid.pose.core.vision.region.RegionSearch;
import org.autoid.pose.core.vision.image.RgbU8;

import java.time.Instant;
import java.util.ArrayList;
import java.util.Collection;
import java.util.List;
import java.util.Set;
import java.util.Objects;
import java.util.Optional;

/**
 * One frame of the paper's §5.2 loop, steps 3–5, for every tag in the reader's field: detect the
 * markers, then match them to the boxes whose ONS/PML lookup has found them ({@link BoxMatcher})
 * and give each tag its outcome. {@link #analyze} is the single entry point; the live
 * {@link Station} and the window's renderer both call it.
 *
 * <p>Pure: no threads, no IO, no clock other than the stage timings. What the lookups know is read
 * through {@link Lookups}, which answers at once. Not thread-safe (the detector keeps its buffers
 * between frames): one analyzer per detection thread.
 */
public final class FrameAnalyzer {
    /** What is known about the tags in the field, answered without blocking. */
    public interface Lookups {
        /** The tag's EPC, when it is one this station decodes. */
        Optional<Epc> decode(String epcHex);

        /** The lookup's state for the EPC's class (a live station may start a lookup elsewhere). */
        LookupState state(Epc epc, String epcHex);

        /** Every box class the lookups have found so far: markers of these boxes are tracked even while their tag is not in the field. */
        default Collection<BoxDimensions> knownBoxes() {
            return List.of();
        }
    }

    /**
     * What the reader said about the field, for identity on the table (issue 13): when each tag
     * arrived, on which antennas and when the last successful read saw it, when the reader last
     * answered at all, and why a tag that is gone left.
     */
    public interface ReadState {
        Instant arrivedAt(TagRead tag);

        Set<Integer> antennas(TagRead tag);

        Instant readAt(TagRead tag);

        /** The last successful read; null when not known (then every track counts as covered by a read, as before issue 13). */
        Instant lastReadAt();

        /**
         * The latest arrival of a tag in the field, or null when not kept (then each tag's {@link #arrivedAt} is looked at):
         * a tracked frame long after it needs no look at the tags (issue 16: that look, cold after the frame period, was
         * 5–10 µs of a 0.1 ms tracked frame).
         */
        default Instant lastArrivalAt() {
            return null;
        }

        /** Why a tag no longer in the field left ({@code reader offline}), or null for an ordinary departure. */
        default String departureReason(String epcHex) {
            return null;
        }

        /** From the field alone (the window's renderer): arrival and read = the sighting's time, its one antenna, reads not known. */
        static ReadState of(List<TagRead> field) {
            return new ReadState() {
                public Instant arrivedAt(TagRead tag) { return tag.time(); }
                public Set<Integer> antennas(TagRead tag) { return tag.antenna() > 0 ? Set.of(tag.antenna()) : Set.of(); }
                public Instant readAt(TagRead tag) { return tag.time(); }
                public Instant lastReadAt() { return null; }
            };
        }
    }

    /**
     * What a frame event needs.
     *
     * @param detection   markers and rejections; null when the frame's size is not the camera's
     * @param results     one per tag in the field, in the field's order
     * @param detectNanos time spent detecting
     * @param poseNanos   time spent on the lookups' answers and matching markers to boxes
     * @param regionsOnly the detector searched only around the expected markers (a tracked frame, {@link RegionSearch})
     * @param identity    the tracker's and binder's frame (tracks, bindings, their events, their cost); null when detection could not run
     * @param changeNanos of {@code detectNanos}: the change grid and the arrival check that decide whether the frame is searched whole
     */
    public record Analysis(DetectionResult detection, List<TagResult> results, long detectNanos, long poseNanos, boolean regionsOnly,
                           TableTracker.Step identity, long changeNanos) {
        public Analysis {
            results = List.copyOf(results);
        }

        public Analysis(DetectionResult detection, List<TagResult> results, long detectNanos, long poseNanos) {
            this(detection, results, detectNanos, poseNanos, false, null, 0);
        }
    }

    private final CameraParams camera;
    private final RegionSearch detector;
    /** Something changed away from the tracked markers: a box may have come into view (issue 13, docs/station.md). */
    private final ChangeDetector change = ChangeDetector.interleaved();
    private final BoxMatcher matcher;
    private final TableTracker identity;
    /** The last frame's identity step: which tags had a track (a tag that arrived and has none makes the next frame whole). */
    private TableTracker.Step lastStep;
    private final long origin = Instant.now().getEpochSecond();
    private double lastT = Double.NEGATIVE_INFINITY;

    public FrameAnalyzer(CameraParams camera, boolean paperModel, double moduleTolerance, DetectorConfig detector) {
        this(camera, paperModel, moduleTolerance, detector, AntennaZones.NONE);
    }

    /**
     * @param paperModel      the paper's camera model instead of the exact one
     * @param moduleTolerance relative module fit accepted ({@link PoseSolver})
     */
    public FrameAnalyzer(CameraParams camera, boolean paperModel, double moduleTolerance, DetectorConfig detector, AntennaZones zones) {
        this(camera, paperModel, moduleTolerance, detector, 1, zones);
    }

    /**
     * @param fullFrameEvery the whole frame is searched every this many frames, in between only around the
     *                       last frame's markers ({@link RegionSearch}); 1: every frame whole
     * @param zones          the reader antennas' zones on the table (issue 13), {@link AntennaZones#NONE} for none
     */
    public FrameAnalyzer(CameraParams camera, boolean paperModel, double moduleTolerance, DetectorConfig detector, int fullFrameEvery,
                         AntennaZones zones) {
        this.camera = Objects.requireNonNull(camera, "camera");
        this.detector = new RegionSearch(detector, fullFrameEvery);
        CameraModel cm = paperModel ? new PaperCamera(camera) : new ExactCamera(camera);
        this.matcher = new BoxMatcher(new PoseFinder(new PoseSolver(cm, moduleTolerance)));
        this.identity = new TableTracker(matcher, TrackerConfig.DEFAULT, BinderConfig.STATION, zones); // reads stamped by their request (Station)
    }

    /** The analyzer a station with this configuration uses. */
    public static FrameAnalyzer of(StationConfig cfg) {
        return new FrameAnalyzer(cfg.camera(), cfg.paperModel(), cfg.moduleTolerance(), cfg.detector(), cfg.fullFrameEvery(), cfg.antennaZones());
    }

    public CameraParams camera() {
        return camera;
    }

    /** Analyzes one frame against the tags in the reader's field (in arrival order). */
    public Analysis analyze(Frame frame, List<TagRead> field, Lookups lookups) {
        return analyze(frame, field, lookups, ReadState.of(field));
    }

    /**
     * Whether a tag arrived within the arrival window and no track holds it yet: its box may be
     * anywhere in view, not where the tracked markers are, so the whole frame is searched until it
     * is bound or the window has passed (at most 2 s of whole frames an arrival; docs/performance.md).
     */
    private boolean awaitsItsBox(Frame frame, List<TagRead> field, ReadState reads) {
        if (field.isEmpty() || frame.time() == null) return false;
        double t = seconds(frame.time()), window = BinderConfig.STATION.arrivalWindowS();
        Instant latest = reads.lastArrivalAt();
        if (latest != null && t - seconds(latest) > window) return false;
        // the arrival's time first: a tag in the field for longer needs no look at the last step's outcomes
        for (int i = 0, n = field.size(); i < n; i++) {
            TagRead r = field.get(i);
            if (t - seconds(reads.arrivedAt(r)) <= window && !placedLastFrame(r.epcHex())) return true;
        }
        return false;
    }

    /** Whether the last frame gave {@code epcHex} a track by a rule (module, arrival, zone). */
    private boolean placedLastFrame(String epcHex) {
        TableTracker.Outcome o = lastStep == null ? null : lastStep.outcomes().get(epcHex);
        return o != null && o.boundBy() != null;
    }

    /** Seconds on the frames' clock (from the analyzer's creation), never going back. */
    private double seconds(Instant i) {
        return i == null ? Double.NEGATIVE_INFINITY : (i.getEpochSecond() - origin) + i.getNano() / 1e9;
    }

    /**
     * Analyzes one frame: markers, lookups, then identity on the table — the markers tracked, the
     * EPCs bound to tracks (module, arrival, zone), each tag's pose from the marker of its track.
     */
    public Analysis analyze(Frame frame, List<TagRead> field, Lookups lookups, ReadState reads) {
        long t0 = System.nanoTime();
        RgbU8 image = frame.image();
        boolean sizeOk = image.width == camera.width() && image.height == camera.height();
        // a change away from every tracked marker makes this frame whole, so a new box's marker is seen as it comes into
        // view, before the read that names it (else the binder waits a poll); run on every frame, to keep its last grid
        boolean changed = sizeOk && change.changedOutside(image, detector.expected());
        if (sizeOk && (changed || awaitsItsBox(frame, field, reads))) detector.searchWholeFrameNext();
        long tSearch = System.nanoTime();
        DetectionResult det = sizeOk ? detector.detect(image) : null;
        long tDet = System.nanoTime();
        TagResult[] out = new TagResult[field.size()];
        List<Integer> resolvedIdx = new ArrayList<>();
        List<BoxDimensions> boxes = new ArrayList<>();
        List<ObjectInfo> infos = new ArrayList<>();
        for (int i = 0; i < field.size(); i++) {
            String hex = field.get(i).epcHex();
            Optional<Epc> epc = lookups.decode(hex);
            if (!sizeOk) {
                out[i] = new TagResult(hex, epc, Optional.empty(), TagResult.Status.ERROR, null, "frame is " + image.width + "x"
                        + image.height + " but the camera file says " + camera.width() + "x" + camera.height());
                continue;
            }
            if (epc.isEmpty()) {
                out[i] = new TagResult(hex, epc, Optional.empty(), TagResult.Status.LOOKUP_FAILED, null,
                        hex + ": unknown scheme, not an EPC this station decodes (GID-96, SGTIN-96, SSCC-96)");
                continue;
            }
            LookupState s = lookups.state(epc.get(), hex);
            if (s instanceof LookupState.Pending) {
                out[i] = new TagResult(hex, epc, Optional.empty(), TagResult.Status.LOOKUP_PENDING, null,
                        "looking up " + epc.get().toPureUri() + " (ONS, PML)");
            } else if (s instanceof LookupState.Failed fl) {
                out[i] = new TagResult(hex, epc, Optional.empty(), TagResult.Status.LOOKUP_FAILED, null, fl.error());
            } else if (s instanceof LookupState.Found fd) {
                ObjectInfo info = fd.info().withEpc(epc.get());
                resolvedIdx.add(i);
                boxes.add(info.dimensions());
                infos.add(info);
            }
        }
        TableTracker.Step step = null;
        if (det != null) {
            List<FieldTag> tags = new ArrayList<>();
            for (int k = 0; k < boxes.size(); k++) {
                TagRead r = field.get(resolvedIdx.get(k));
                tags.add(new FieldTag(r.epcHex(), boxes.get(k), seconds(reads.arrivedAt(r)), reads.antennas(r), seconds(reads.readAt(r))));
            }
            java.util.Set<String> here = new java.util.HashSet<>();
            for (TagRead r : field) here.add(r.epcHex());
            for (String bound : identity.bindings().keySet()) {
                String why = here.contains(bound) ? null : reads.departureReason(bound);
                if (why != null) identity.departing(bound, why);
            }
            double t = Math.max(lastT, seconds(frame.time()));
            lastT = t;
            Instant lr = reads.lastReadAt();
            step = identity.step(t, det, tags, lookups.knownBoxes(), lr == null ? Double.POSITIVE_INFINITY : seconds(lr), frame.still());
            lastStep = step;
            for (int k = 0; k < boxes.size(); k++) {
                int i = resolvedIdx.get(k);
                String hex = field.get(i).epcHex();
                TableTracker.Outcome o = step.outcomes().get(hex);
                FramePose fp = o.pose();
                out[i] = new TagResult(hex, lookups.decode(hex), Optional.of(infos.get(k)), status(fp), fp, o.message(), o.trackId(),
                        o.boundBy() == null ? null : o.boundBy().word);
            }
        }
        return new Analysis(det, List.of(out), tDet - t0, System.nanoTime() - tDet, sizeOk && detector.lastWasRegions(), step, tSearch - t0);
    }

    private static TagResult.Status status(FramePose fp) {
        return switch (fp.status()) {
            case OK -> TagResult.Status.OK;
            case NO_MARKER -> TagResult.Status.NO_MARKER;
            case AMBIGUOUS -> TagResult.Status.AMBIGUOUS;
            case ERROR -> TagResult.Status.ERROR;
        };
    }
}

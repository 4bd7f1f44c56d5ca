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
import org.autoid.pose.core.vision.DetectionResult;
import org.autoid.pose.core.vision.DetectorConfig;
import org.autoid.pose.core.vision.MarkerDetector;
import org.autoid.pose.core.vision.image.RgbU8;

import java.util.ArrayList;
import java.util.List;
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
    }

    /**
     * What a frame event needs.
     *
     * @param detection   markers and rejections; null when the frame's size is not the camera's
     * @param results     one per tag in the field, in the field's order
     * @param detectNanos time spent detecting
     * @param poseNanos   time spent on the lookups' answers and matching markers to boxes
     */
    public record Analysis(DetectionResult detection, List<TagResult> results, long detectNanos, long poseNanos) {
        public Analysis {
            results = List.copyOf(results);
        }
    }

    private final CameraParams camera;
    private final MarkerDetector detector;
    private final BoxMatcher matcher;

    /**
     * @param paperModel      the paper's camera model instead of the exact one
     * @param moduleTolerance relative module fit accepted ({@link PoseSolver})
     */
    public FrameAnalyzer(CameraParams camera, boolean paperModel, double moduleTolerance, DetectorConfig detector) {
        this.camera = Objects.requireNonNull(camera, "camera");
        this.detector = new MarkerDetector(detector);
        CameraModel cm = paperModel ? new PaperCamera(camera) : new ExactCamera(camera);
        this.matcher = new BoxMatcher(new PoseFinder(new PoseSolver(cm, moduleTolerance)));
    }

    /** The analyzer a station with this configuration uses. */
    public static FrameAnalyzer of(StationConfig cfg) {
        return new FrameAnalyzer(cfg.camera(), cfg.paperModel(), cfg.moduleTolerance(), cfg.detector());
    }

    public CameraParams camera() {
        return camera;
    }

    /** Analyzes one frame against the tags in the reader's field (in arrival order). */
    public Analysis analyze(Frame frame, List<TagRead> field, Lookups lookups) {
        long t0 = System.nanoTime();
        RgbU8 image = frame.image();
        boolean sizeOk = image.width == camera.width() && image.height == camera.height();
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
                        hex + " is not an EPC this station decodes (GID-96, SGTIN-96, SSCC-96)");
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
        if (!boxes.isEmpty()) {
            List<FramePose> poses = matcher.match(det, boxes);
            for (int k = 0; k < poses.size(); k++) {
                int i = resolvedIdx.get(k);
                FramePose fp = poses.get(k);
                String hex = field.get(i).epcHex();
                out[i] = new TagResult(hex, lookups.decode(hex), Optional.of(infos.get(k)), status(fp), fp, fp.message());
            }
        }
        return new Analysis(det, List.of(out), tDet - t0, System.nanoTime() - tDet);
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

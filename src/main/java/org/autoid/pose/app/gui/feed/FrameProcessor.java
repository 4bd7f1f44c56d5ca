package org.autoid.pose.app.gui.feed;

import org.autoid.pose.adapter.camera.Frame;
import org.autoid.pose.adapter.reader.TagRead;
import org.autoid.pose.app.gui.model.FrameResult;
import org.autoid.pose.core.autoid.Epc;
import org.autoid.pose.core.autoid.ObjectInfo;
import org.autoid.pose.core.geometry.CameraParams;
import org.autoid.pose.core.geometry.PoseSolver;
import org.autoid.pose.core.pose.FramePose;
import org.autoid.pose.core.sim.GroundTruth;
import org.autoid.pose.core.vision.DetectionResult;
import org.autoid.pose.core.vision.DetectorConfig;
import org.autoid.pose.core.vision.image.RgbU8;
import org.autoid.pose.station.FrameAnalyzer;
import org.autoid.pose.station.LookupState;
import org.autoid.pose.station.TagResult;

import java.time.Instant;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;

/**
 * The renderer-only feed's analysis: the station's {@link FrameAnalyzer}, with the rendered box's
 * EPC in the field and its PML data known (there is no reader and no ONS here). One per feed
 * thread (not thread-safe, like the detector).
 */
public final class FrameProcessor {
    /** The module tolerance the batch and the station use by default. */
    public static final double MODULE_TOLERANCE = PoseSolver.DEFAULT_MODULE_TOLERANCE;

    private FrameAnalyzer analyzer;
    private long seq;

    public FrameProcessor(CameraParams camera) { setCamera(camera); }

    public void setCamera(CameraParams cam) {
        if (analyzer == null || !cam.equals(analyzer.camera()))
            analyzer = new FrameAnalyzer(cam, false, MODULE_TOLERANCE, DetectorConfig.defaults());
    }

    public CameraParams camera() { return analyzer.camera(); }

    /** Detects and solves one frame; {@code captureStage} names the time already spent getting it. */
    public FrameResult process(RgbU8 frame, ObjectInfo info, String captureStage, long captureNanos, String source, GroundTruth truth) {
        List<FrameResult.StageTime> t = new ArrayList<>();
        t.add(new FrameResult.StageTime(captureStage, captureNanos));
        Optional<Epc> epc = info == null ? Optional.empty() : info.epc();
        List<TagRead> field = epc.map(e -> List.of(new TagRead(e.toHex(), 0, Instant.now()))).orElse(List.of());
        FrameAnalyzer.Analysis a = analyzer.analyze(new Frame(frame, ++seq, Instant.now(), System.nanoTime(), captureNanos / 1e6),
                field, new FrameAnalyzer.Lookups() {
                    @Override public Optional<Epc> decode(String epcHex) { return epc; }
                    @Override public LookupState state(Epc e, String epcHex) { return new LookupState.Found(info); }
                });
        DetectionResult det = a.detection();
        FramePose pose;
        if (a.results().isEmpty()) {
            pose = FramePose.error(info == null ? "no PML data for the box" : "no EPC in the box's PML");
        } else {
            TagResult r = a.results().get(0);
            pose = r.pose() != null ? r.pose() : FramePose.error(r.message());
        }
        if (det != null) {
            long[] st = det.stageNanos();
            for (int i = 0; i < st.length && i < DetectionResult.STAGES.length; i++) t.add(new FrameResult.StageTime(DetectionResult.STAGES[i], st[i]));
            t.add(new FrameResult.StageTime("pose", a.poseNanos()));
        }
        return new FrameResult(frame, camera(), det, pose, t, source, truth);
    }
}

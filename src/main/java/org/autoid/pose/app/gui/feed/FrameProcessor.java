package org.autoid.pose.app.gui.feed;

import org.autoid.pose.app.gui.model.FrameResult;
import org.autoid.pose.core.autoid.ObjectInfo;
import org.autoid.pose.core.geometry.CameraParams;
import org.autoid.pose.core.geometry.ExactCamera;
import org.autoid.pose.core.geometry.PoseSolver;
import org.autoid.pose.core.pose.FramePose;
import org.autoid.pose.core.pose.PoseFinder;
import org.autoid.pose.core.sim.GroundTruth;
import org.autoid.pose.core.vision.DetectionResult;
import org.autoid.pose.core.vision.MarkerDetector;
import org.autoid.pose.core.vision.image.RgbU8;

import java.util.ArrayList;
import java.util.List;

/** Detector + pose finder for one feed thread (not thread-safe, like the detector). */
public final class FrameProcessor {
    /** The module tolerance the batch uses. */
    public static final double MODULE_TOLERANCE = 0.12;

    private final MarkerDetector detector = new MarkerDetector();
    private CameraParams camera;
    private PoseFinder finder;

    public FrameProcessor(CameraParams camera) { setCamera(camera); }

    public void setCamera(CameraParams cam) {
        if (!cam.equals(camera)) {
            camera = cam;
            finder = new PoseFinder(new PoseSolver(new ExactCamera(cam), MODULE_TOLERANCE));
        }
    }

    public CameraParams camera() { return camera; }

    /** Detects and solves one frame; {@code captureStage} names the time already spent getting it. */
    public FrameResult process(RgbU8 frame, ObjectInfo info, String captureStage, long captureNanos, String source, GroundTruth truth) {
        List<FrameResult.StageTime> t = new ArrayList<>();
        t.add(new FrameResult.StageTime(captureStage, captureNanos));
        FramePose pose;
        DetectionResult det = null;
        if (frame.width != camera.width() || frame.height != camera.height()) {
            pose = FramePose.error("frame is " + frame.width + "x" + frame.height + " but the camera settings say "
                    + camera.width() + "x" + camera.height());
        } else {
            det = detector.detect(frame);
            long[] st = det.stageNanos();
            for (int i = 0; i < st.length && i < DetectionResult.STAGES.length; i++) t.add(new FrameResult.StageTime(DetectionResult.STAGES[i], st[i]));
            long p0 = System.nanoTime();
            pose = info == null ? FramePose.error("no PML data for the box") : finder.find(det, info.dimensions());
            t.add(new FrameResult.StageTime("pose", System.nanoTime() - p0));
        }
        return new FrameResult(frame, camera, det, pose, t, source, truth);
    }
}

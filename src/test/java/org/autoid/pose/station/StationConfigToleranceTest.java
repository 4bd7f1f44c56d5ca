package org.autoid.pose.station;

import org.autoid.pose.core.geometry.CameraParams;
import org.autoid.pose.core.geometry.PoseSolver;
import org.autoid.pose.adapter.camera.FolderFrameSource;
import org.autoid.pose.adapter.reader.BriReaderConfig;
import org.autoid.pose.adapter.reader.sim.BriSimulator;
import org.autoid.pose.core.vision.image.RgbU8;
import org.junit.jupiter.api.Test;

import java.util.List;

import static org.assertj.core.api.Assertions.assertThat;

/** The station's module tolerance: the camera model's default unless configured (docs/pose.md, "Why 8 %"). */
class StationConfigToleranceTest {
    @Test
    void theModelsDefaultUnlessSet() {
        CameraParams cam = CameraParams.paperRig();
        try (BriSimulator bs = new BriSimulator()) {
            assertThat(builder(cam, bs).build().moduleTolerance()).isEqualTo(PoseSolver.DEFAULT_MODULE_TOLERANCE);
            assertThat(builder(cam, bs).paperModel(true).build().moduleTolerance()).isEqualTo(PoseSolver.PAPER_MODULE_TOLERANCE);
            assertThat(builder(cam, bs).paperModel(true).moduleTolerance(0.05).build().moduleTolerance()).isEqualTo(0.05);
        }
    }

    private static StationConfig.Builder builder(CameraParams cam, BriSimulator bs) {
        return StationConfig.builder(FolderFrameSource.ofImages(List.of(new RgbU8(cam.width(), cam.height())), 20, true), bs.newInProcessReader(BriReaderConfig.defaults()), cam);
    }
}

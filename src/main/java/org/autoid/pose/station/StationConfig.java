package org.autoid.pose.station;

import org.autoid.pose.adapter.camera.FrameSource;
import org.autoid.pose.adapter.ons.OnsResolver;
import org.autoid.pose.adapter.ons.StaticOnsTable;
import org.autoid.pose.adapter.pml.PmlClient;
import org.autoid.pose.adapter.reader.TagReader;
import org.autoid.pose.core.geometry.CameraParams;
import org.autoid.pose.core.geometry.PoseSolver;
import org.autoid.pose.core.vision.DetectorConfig;
import org.autoid.pose.core.vision.region.RegionSearch;

import org.autoid.pose.core.track.AntennaZones;

import java.time.Duration;
import java.util.Objects;

/**
 * What a {@link Station} is made of. The station owns the source and the reader once started and
 * closes them when it stops.
 *
 * @param source          where frames come from
 * @param reader          the RFID reader
 * @param camera          the camera's parameters (geometry.md); frames of another size are errors
 * @param paperModel      the paper's camera model instead of the exact one
 * @param detector        detector settings
 * @param ons             EPC → PML URL (DNS or a static table)
 * @param pml             PML fetcher
 * @param pollPeriod      how often the reader is read
 * @param misses          reads without a tag before it counts as gone
 * @param lookupTimeout   an ONS + PML lookup that takes longer fails (and is retried later)
 * @param lookupRetry     a failed lookup is tried again after this long (while its tag is in the field)
 * @param moduleTolerance relative module fit accepted (PoseSolver)
 * @param startupWait     capture starts only once a tag is in the field and its lookup has finished, or after
 *                        this long (zero: at once, for live cameras; a folder played once wants its first
 *                        frames to count)
 * @param fullFrameEvery  live detection searches the whole frame every this many frames and, in between, only
 *                        around the last markers (RegionSearch; 1 = always the whole frame)
 * @param antennaZones    which part of the table each reader antenna covers ({@code --antenna-zones}); none by default
 */
public record StationConfig(FrameSource source, TagReader reader, CameraParams camera, boolean paperModel,
                            DetectorConfig detector, OnsResolver ons, PmlClient pml, Duration pollPeriod, int misses,
                            Duration lookupTimeout, Duration lookupRetry, double moduleTolerance,
                            Duration startupWait, int fullFrameEvery, AntennaZones antennaZones) {
    public StationConfig {
        Objects.requireNonNull(source, "source");
        Objects.requireNonNull(reader, "reader");
        Objects.requireNonNull(camera, "camera");
        Objects.requireNonNull(detector, "detector");
        Objects.requireNonNull(ons, "ons");
        Objects.requireNonNull(pml, "pml");
        Objects.requireNonNull(pollPeriod, "pollPeriod");
        Objects.requireNonNull(lookupTimeout, "lookupTimeout");
        Objects.requireNonNull(lookupRetry, "lookupRetry");
        Objects.requireNonNull(startupWait, "startupWait");
        if (fullFrameEvery < 1) throw new IllegalArgumentException("fullFrameEvery must be at least 1, not " + fullFrameEvery);
        antennaZones = antennaZones == null ? AntennaZones.NONE : antennaZones;
    }

    /** Defaults: exact model, auto polarity, the embedded ONS table, 250 ms polls, 3 misses, 5 s lookup timeout, 2 s retry, 12 % module tolerance. */
    public static Builder builder(FrameSource source, TagReader reader, CameraParams camera) {
        return new Builder(source, reader, camera);
    }

    public static final class Builder {
        private final FrameSource source;
        private final TagReader reader;
        private final CameraParams camera;
        private boolean paperModel;
        private DetectorConfig detector = DetectorConfig.defaults();
        private OnsResolver ons;
        private PmlClient pml;
        private Duration pollPeriod = Duration.ofMillis(250);
        private int misses = 3;
        private Duration lookupTimeout = Duration.ofSeconds(5);
        private Duration lookupRetry = Duration.ofSeconds(2);
        /** NaN: the model's default ({@link PoseSolver#DEFAULT_MODULE_TOLERANCE}, the paper's {@link PoseSolver#PAPER_MODULE_TOLERANCE}). */
        private double moduleTolerance = Double.NaN;
        private AntennaZones antennaZones = AntennaZones.NONE;
        private Duration startupWait = Duration.ZERO;
        private int fullFrameEvery = RegionSearch.DEFAULT_FULL_FRAME_EVERY;

        private Builder(FrameSource source, TagReader reader, CameraParams camera) {
            this.source = source;
            this.reader = reader;
            this.camera = camera;
        }

        public Builder paperModel(boolean v) { paperModel = v; return this; }
        public Builder detector(DetectorConfig v) { detector = v; return this; }
        public Builder ons(OnsResolver v) { ons = v; return this; }
        public Builder pml(PmlClient v) { pml = v; return this; }
        public Builder pollPeriod(Duration v) { pollPeriod = v; return this; }
        public Builder misses(int v) { misses = v; return this; }
        public Builder lookupTimeout(Duration v) { lookupTimeout = v; return this; }
        public Builder lookupRetry(Duration v) { lookupRetry = v; return this; }
        public Builder moduleTolerance(double v) { moduleTolerance = v; return this; }
        public Builder startupWait(Duration v) { startupWait = v; return this; }
        public Builder fullFrameEvery(int v) { fullFrameEvery = v; return this; }
        public Builder antennaZones(AntennaZones v) { antennaZones = v; return this; }

        public StationConfig build() {
            return new StationConfig(source, reader, camera, paperModel, detector,
                    ons != null ? ons : StaticOnsTable.embedded(), pml != null ? pml : new PmlClient(),
                    pollPeriod, misses, lookupTimeout, lookupRetry,
                    !Double.isNaN(moduleTolerance) ? moduleTolerance : paperModel ? PoseSolver.PAPER_MODULE_TOLERANCE : PoseSolver.DEFAULT_MODULE_TOLERANCE,
                    startupWait, fullFrameEvery, antennaZones);
        }
    }
}

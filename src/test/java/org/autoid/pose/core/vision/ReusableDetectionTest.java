package org.autoid.pose.core.vision;

import org.autoid.pose.adapter.image.RenderedScenes;
import org.autoid.pose.core.sim.SceneSpec;
import org.autoid.pose.core.sim.SceneSuites;
import org.autoid.pose.core.vision.image.RgbU8;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

/**
 * The reusable result (issue 16) holds exactly what the returned one does: one {@link ReusableDetection} filled frame
 * after frame by one detector reads every scene as another detector's {@link DetectionResult} — markers, their corners
 * and bits to the last bit, threshold, candidates, rejections with their reasons — and keeps nothing of the frame before.
 */
class ReusableDetectionTest {
    @ParameterizedTest(name = "{0} at {1}x{2}")
    @CsvSource({"nominal, 640, 480", "highlight, 320, 240", "real-light, 640, 480", "gradient-shadow, 320, 240", "motion-blur, 320, 240", "empty-highlight, 640, 480"})
    void theReusableResultReadsEverySceneAsTheReturnedOne(String suite, int w, int h) {
        MarkerDetector returning = new MarkerDetector(), filling = new MarkerDetector();
        ReusableDetection into = new ReusableDetection();
        List<String> differ = new ArrayList<>();
        int markers = 0, rejections = 0, i = -1;
        for (SceneSpec spec : SceneSuites.suite(suite, 25, 2002, w, h)) {
            i++;
            RgbU8 frame = RenderedScenes.renderWithJpeg(spec).image();
            for (boolean every : new boolean[] {false, true}) {
                DetectionResult a = every ? returning.detectEveryMarker(frame) : returning.detect(frame);
                ReusableDetection b = every ? filling.detectEveryMarker(frame, into) : filling.detect(frame, into);
                assertThat(b).isSameAs(into);
                String where = i + (every ? " (every marker)" : "");
                differ.addAll(differences(where, a, b));
                differ.addAll(differences(where + " toResult", a, b.toResult()));
                markers += a.markers().size();
                rejections += a.rejections().size();
            }
        }
        assertThat(rejections).as("rejections compared").isPositive();
        if (!suite.startsWith("empty")) assertThat(markers).as("markers compared").isGreaterThan(25);
        assertThat(differ).as("scenes the reusable result reads differently").isEmpty();
    }

    private static List<String> differences(String where, DetectionResult a, ReusableDetection b) {
        List<String> d = new ArrayList<>();
        if (a.markers().size() != b.markerCount()) d.add(where + ": " + a.markers().size() + " markers, reusable " + b.markerCount());
        else for (int m = 0; m < b.markerCount(); m++) {
            MarkerObservation x = a.markers().get(m);
            boolean same = x.side() == b.side(m) && x.u() == b.u(m) && x.v() == b.v(m) && x.angleImgDeg() == b.angleImgDeg(m)
                    && x.modulePx() == b.modulePx(m) && x.quality() == b.quality(m) && x.edgeRmsPx() == b.edgeRmsPx(m)
                    && x.polarity() == b.polarity(m) && x.threshold() == b.markerThreshold(m);
            for (int k = 0; k < 8; k++) same &= x.corner(k) == b.corner(m, k);
            for (int k = 0; k < 5; k++) same &= x.bit(k) == b.bit(m, k);
            if (!same) d.add(where + ": marker " + m + " " + x + ", reusable " + b.observation(m));
        }
        if (a.threshold().value() != b.thresholdValue() || a.threshold().method() != b.thresholdMethod() || a.usedLocal() != b.usedLocal()
                || a.candidates() != b.candidates())
            d.add(where + ": threshold " + a.threshold() + " local " + a.usedLocal() + " candidates " + a.candidates() + ", reusable "
                    + b.thresholdValue() + " " + b.thresholdMethod() + " " + b.usedLocal() + " " + b.candidates());
        if (a.rejections().size() != b.rejectionCount()) d.add(where + ": " + a.rejections().size() + " rejections, reusable " + b.rejectionCount());
        else for (int r = 0; r < b.rejectionCount(); r++) {
            DetectionResult.Rejection x = a.rejections().get(r);
            if (x.u() != b.rejectionU(r) || x.v() != b.rejectionV(r) || !x.reason().equals(b.rejectionReason(r)))
                d.add(where + ": rejection " + r + " " + x + ", reusable " + b.rejectionReason(r));
        }
        return d;
    }

    private static List<String> differences(String where, DetectionResult a, DetectionResult b) {
        List<String> d = new ArrayList<>();
        if (a.markers().size() != b.markers().size()) return List.of(where + ": " + a.markers().size() + " markers, " + b.markers().size());
        for (int m = 0; m < a.markers().size(); m++) {
            MarkerObservation x = a.markers().get(m), y = b.markers().get(m);
            if (!x.toString().equals(y.toString()) || !Arrays.equals(x.corners(), y.corners()) || !Arrays.equals(x.bits(), y.bits())
                    || x.quality() != y.quality() || x.edgeRmsPx() != y.edgeRmsPx())
                d.add(where + ": marker " + m + " " + x + ", " + y);
        }
        if (!a.threshold().equals(b.threshold()) || a.usedLocal() != b.usedLocal() || a.candidates() != b.candidates())
            d.add(where + ": threshold " + a.threshold() + ", " + b.threshold());
        if (!a.rejections().equals(b.rejections())) d.add(where + ": rejections " + a.rejections() + ", " + b.rejections());
        if (a.stageNanos().length != b.stageNanos().length) d.add(where + ": stage times");
        return d;
    }

    @Test
    void aFrameWithoutAMarkerLeavesNothingOfTheFrameBefore() {
        SceneSpec spec = SceneSuites.suite(SceneSuites.NOMINAL, 1, 2002, 640, 480).get(0);
        MarkerDetector det = new MarkerDetector();
        ReusableDetection into = new ReusableDetection();
        assertThat(det.detect(RenderedScenes.renderWithJpeg(spec).image(), into).markerCount()).isEqualTo(1);
        RgbU8 blank = new RgbU8(640, 480);
        Arrays.fill(blank.data, (byte) 120);
        det.detect(blank, into);
        assertThat(into.found()).isFalse();
        assertThat(into.markerCount()).isZero();
        assertThat(into.toResult().markers()).isEmpty();
        assertThatThrownBy(() -> into.side(0)).isInstanceOf(IndexOutOfBoundsException.class).hasMessageContaining("marker 0 of 0");
    }
}

package org.autoid.pose.core.calib;

import org.autoid.pose.core.vision.MarkerDetector;
import org.autoid.pose.core.vision.MarkerObservation;
import org.autoid.pose.core.vision.image.RgbU8;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

/**
 * One image of the calibration sheet, detected and identified: what both the CLI and the window's
 * wizard turn a photo into before the fit. Keeps every detection (to draw the unidentified ones too)
 * and the sheet matches, and the height of the surface the sheet lay on.
 *
 * @param width    image width (pixels); all views of one calibration share it
 * @param height   image height
 * @param detected every marker the detector found
 * @param matches  those identified as sheet markers ({@link SheetMatcher})
 * @param sheetZ   height (metres) of the surface under the sheet, 0 for the table
 */
public record SheetView(int width, int height, List<MarkerObservation> detected, List<SheetMatcher.Match> matches, double sheetZ) {
    public SheetView {
        detected = List.copyOf(detected);
        matches = List.copyOf(matches);
    }

    /** Detects the markers in {@code image} and identifies them on {@code sheet}. The detector is not thread-safe: one per thread. */
    public static SheetView detect(MarkerDetector detector, CalibrationSheet sheet, RgbU8 image, double sheetZ) {
        List<MarkerObservation> found = detector.detectEveryMarker(image).markers();
        return new SheetView(image.width, image.height, found, SheetMatcher.match(sheet, found), sheetZ);
    }

    public int identified() { return matches.size(); }

    /** Whether the calibrator accepts the view ({@link CameraCalibrator#MIN_MARKERS_PER_VIEW} identified markers). */
    public boolean enough() { return matches.size() >= CameraCalibrator.MIN_MARKERS_PER_VIEW; }

    /** "N markers detected, M identified on the sheet". */
    public String summary() {
        return String.format(Locale.ROOT, "%d markers detected, %d identified on the sheet", detected.size(), matches.size());
    }

    /** The calibrator's input for this view, named {@code name} (the name its refusals use). */
    public CameraCalibrator.View toView(String name) {
        List<CameraCalibrator.Corners> cs = new ArrayList<>(matches.size());
        for (SheetMatcher.Match m : matches) cs.add(new CameraCalibrator.Corners(m.marker(), m.seen().corners()));
        return new CameraCalibrator.View(name, cs, sheetZ);
    }
}

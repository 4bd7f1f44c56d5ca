package org.autoid.pose.app.gui.calib;

/**
 * The calibrator's refusals name the command line's options (docs/calibration.md); in the window
 * the same advice names the wizard's controls instead.
 */
public final class CalibrationTerms {
    private CalibrationTerms() {}

    private static final String[][] OPTIONS = {
            {"--sheet-origin", "(not available in the window: use pose calibrate)"},
            {"--height-m", "“fix height”"},
            {"--lens-k", "“fix lens k”"},
            {"--sheet-z", "“sheet raised by”"},
            {"--fov", "“fix fov”"},
            {"--max-rms-px", "“max RMS”"},
            {"--sheet", "“sheet”"},
    };

    public static String inWindowTerms(String message) {
        if (message == null) return null;
        String s = message;
        for (String[] o : OPTIONS) s = s.replace(o[0], o[1]);
        return s;
    }
}

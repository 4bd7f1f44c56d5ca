package org.autoid.pose.app.gui.calib;

import org.autoid.pose.core.calib.CalibrationException;

/**
 * The calibrator's refusals in the wizard's words: a setting the refusal advises changing is
 * named by the wizard's control for it (the command line names its option instead).
 */
public final class CalibrationTerms {
    private CalibrationTerms() {}

    /** The wizard's control for a setting. */
    public static String control(CalibrationException.Setting s) {
        return switch (s) {
            case SHEET -> "“sheet”";
            case SHEET_Z -> "“sheet raised by”";
            case HEIGHT -> "“fix height”";
            case FOV -> "“fix fov”";
            case LENS_K -> "“fix lens k”";
        };
    }

    public static String inWindowTerms(CalibrationException refusal) {
        return refusal.message(CalibrationTerms::control);
    }
}

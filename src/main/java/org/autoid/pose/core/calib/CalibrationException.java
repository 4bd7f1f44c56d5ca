package org.autoid.pose.core.calib;

/** The views do not allow a calibration; the message says why and what to do. */
public final class CalibrationException extends RuntimeException {
    public CalibrationException(String message) { super(message); }
}

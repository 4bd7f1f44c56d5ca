package org.autoid.pose.core.calib;

import java.util.ArrayList;
import java.util.List;
import java.util.Objects;
import java.util.function.Function;

/**
 * The views do not allow a calibration: a typed {@link Reason}, and the message saying why and
 * what to do. Where the advice is to change a setting, the message holds a typed {@link Setting},
 * not a command-line option: each front end puts it in its own words ({@link #message(Function)}),
 * the command line as its option, the window as its control.
 */
public final class CalibrationException extends RuntimeException {
    /** Why the calibration was refused. */
    public enum Reason {
        NO_VIEWS, TOO_FEW_MARKERS_IN_VIEW, TOO_FEW_MARKERS, ONE_VIEW_FOR_LENS_K, NOT_CONVERGED, RMS_TOO_HIGH, UNCONSTRAINED
    }

    /** A setting a refusal advises changing. */
    public enum Setting {
        /** which printed sheet the views show */
        SHEET("sheet choice"),
        /** the sheet's height above the table, per view */
        SHEET_Z("the sheet's height"),
        /** a measured camera height, kept fixed */
        HEIGHT("a fixed height"),
        /** a known field of view, kept fixed */
        FOV("a fixed field of view"),
        /** a known lens k, kept fixed */
        LENS_K("a fixed k");

        /** Words for it where no front end names it (logs). */
        public final String plain;

        Setting(String plain) { this.plain = plain; }
    }

    private final Reason reason;
    /** Text and settings in reading order: each element a String or a {@link Setting}. */
    private final List<Object> parts;

    /** A refusal whose message names no setting. */
    public CalibrationException(Reason reason, String message) {
        this(reason, List.of(message));
    }

    private CalibrationException(Reason reason, List<Object> parts) {
        super(render(parts, s -> s.plain));
        this.reason = Objects.requireNonNull(reason, "reason");
        this.parts = List.copyOf(parts);
    }

    /** A refusal whose message is {@code parts} (Strings and {@link Setting}s) in reading order. */
    public static CalibrationException of(Reason reason, Object... parts) {
        for (Object p : parts)
            if (!(p instanceof String) && !(p instanceof Setting)) throw new IllegalArgumentException("not text or a setting: " + p);
        return new CalibrationException(reason, List.of(parts));
    }

    public Reason reason() { return reason; }

    /** The settings the message advises changing, in the order it names them. */
    public List<Setting> settings() {
        List<Setting> out = new ArrayList<>();
        for (Object p : parts) if (p instanceof Setting s) out.add(s);
        return out;
    }

    /** The message with each setting in a front end's words. */
    public String message(Function<Setting, String> names) {
        return render(parts, names);
    }

    private static String render(List<Object> parts, Function<Setting, String> names) {
        StringBuilder sb = new StringBuilder();
        for (Object p : parts) sb.append(p instanceof Setting s ? names.apply(s) : p);
        return sb.toString();
    }
}

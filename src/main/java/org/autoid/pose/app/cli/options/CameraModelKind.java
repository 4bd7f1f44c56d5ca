package org.autoid.pose.app.cli.options;

import picocli.CommandLine;

import java.util.Locale;

/** {@code --model}: the camera model poses are solved with (geometry.md): the exact one, or the paper's approximation. */
public enum CameraModelKind {
    EXACT, PAPER;

    /** As typed and printed: {@code exact}, {@code paper}. */
    @Override
    public String toString() {
        return name().toLowerCase(Locale.ROOT);
    }

    public boolean paper() {
        return this == PAPER;
    }

    /** picocli: case-insensitive {@code exact} or {@code paper}. */
    public static final class Converter implements CommandLine.ITypeConverter<CameraModelKind> {
        @Override
        public CameraModelKind convert(String value) {
            for (CameraModelKind k : values()) if (k.name().equalsIgnoreCase(value.strip())) return k;
            throw new CommandLine.TypeConversionException("must be exact or paper (was '" + value + "')");
        }
    }
}

package org.autoid.pose.app.cli.options;

import org.autoid.pose.core.vision.Polarity;
import picocli.CommandLine;

/** picocli: {@code --polarity auto|light|dark} (case-insensitive) as the core's {@link Polarity}. */
public final class PolarityConverter implements CommandLine.ITypeConverter<Polarity> {
    @Override
    public Polarity convert(String value) {
        for (Polarity p : Polarity.values()) if (p.name().equalsIgnoreCase(value.strip())) return p;
        throw new CommandLine.TypeConversionException("must be auto, light or dark (was '" + value + "')");
    }
}

package org.autoid.pose.app.cli.options;

import picocli.CommandLine;

import java.util.Locale;

/** A frame size {@code WxH} as typed on the command line (16..8192 pixels each way); the one parser of it. */
public record FrameSize(int width, int height) {
    public static final int MIN = 16, MAX = 8192;

    public FrameSize {
        if (width < MIN || height < MIN || width > MAX || height > MAX) {
            throw new IllegalArgumentException("a frame size must be " + MIN + ".." + MAX + " pixels each way, was " + width + "x" + height);
        }
    }

    /** {@code 640x480} (also {@code 640X480}, spaces around the numbers allowed). */
    public static FrameSize parse(String text) {
        String[] wh = text.toLowerCase(Locale.ROOT).split("x");
        try {
            if (wh.length == 2) return new FrameSize(Integer.parseInt(wh[0].trim()), Integer.parseInt(wh[1].trim()));
        } catch (IllegalArgumentException ignored) {
            // below: one message for every bad form
        }
        throw new IllegalArgumentException("must be WxH, e.g. 640x480, each " + MIN + ".." + MAX + " (was " + text + ")");
    }

    @Override
    public String toString() {
        return width + "x" + height;
    }

    /** picocli: {@code --size WxH}. */
    public static final class Converter implements CommandLine.ITypeConverter<FrameSize> {
        @Override
        public FrameSize convert(String value) {
            try {
                return parse(value);
            } catch (IllegalArgumentException e) {
                throw new CommandLine.TypeConversionException(e.getMessage());
            }
        }
    }
}

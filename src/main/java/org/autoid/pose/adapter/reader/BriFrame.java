package org.autoid.pose.adapter.reader;

/** One unit cut from the reader's byte stream by {@link BriLineFramer}: a line, or a line that broke the rules. */
public record BriFrame(Kind kind, String text) {
    public enum Kind {
        /** A well-formed line (without its line end). */
        LINE,
        /** A line over the 255-character limit; {@code text} is its start, for the log. */
        TOO_LONG,
        /** A line with bytes outside printable ASCII; {@code text} shows them as {@code ?}. */
        NON_ASCII
    }

    public static BriFrame line(String text) {
        return new BriFrame(Kind.LINE, text);
    }

    public boolean isLine() {
        return kind == Kind.LINE;
    }
}

package org.autoid.pose.core.vision;

import java.util.Locale;

/**
 * Why a reading or a candidate failed, kept as a constant prefix, a format and its arguments and
 * formatted only when someone asks ({@link #format}): a failure on a frame's path allocates
 * nothing (issue 16), and most failures are never read (a candidate tried again, a rejection past
 * the cap, a reusable result without reasons). Arguments are added in order, as numbers or
 * constant strings ({@link #i}, {@link #d}, {@link #s}); the text is what
 * {@code String.format(Locale.ROOT, prefix + format, args)} gives, or the format itself without
 * arguments. Not thread-safe: one per stage object.
 */
final class Reason {
    private static final int MAX = 4, INT = 0, DOUBLE = 1, TEXT = 2;
    private String prefix, fmt;
    private final int[] kind = new int[MAX];
    private final double[] num = new double[MAX];
    private final String[] text = new String[MAX];
    private int n;

    /** A new reason {@code fmt} (no prefix, no arguments yet). */
    Reason of(String fmt) { prefix = null; this.fmt = fmt; n = 0; return this; }

    /** As {@link #of(String)}, after a constant {@code prefix}. */
    Reason of(String prefix, String fmt) { of(fmt); this.prefix = prefix; return this; }

    /** The next argument, an integer (for %d). */
    Reason i(long v) { kind[n] = INT; num[n++] = v; return this; }

    /** The next argument, a number (for %f). */
    Reason d(double v) { kind[n] = DOUBLE; num[n++] = v; return this; }

    /** The next argument, a string kept by reference (for %s). */
    Reason s(String v) { kind[n] = TEXT; text[n++] = v; return this; }

    /** Copies {@code r} (a reason without a prefix; its text, not linked to it) after {@code prefix}; null → no reason. */
    Reason copy(String prefix, Reason r) {
        if (r == null || r.fmt == null) { clear(); return this; }
        if (r.prefix != null && prefix != null) throw new IllegalArgumentException("two prefixes: " + prefix + " and " + r.prefix);
        this.prefix = prefix != null ? prefix : r.prefix;
        fmt = r.fmt;
        n = r.n;
        for (int k = 0; k < n; k++) { kind[k] = r.kind[k]; num[k] = r.num[k]; text[k] = r.text[k]; }
        return this;
    }

    Reason copy(Reason r) { return copy(null, r); }

    void clear() { prefix = null; fmt = null; n = 0; }

    boolean isSet() { return fmt != null; }

    /** Whether the text starts with {@code s} (a prefix, or the start of a format before its first argument). */
    boolean startsWith(String s) { return prefix != null ? prefix.startsWith(s) : fmt != null && fmt.startsWith(s); }

    /** Whether the text contains {@code word} (a word of the prefix or the format, not of an argument). */
    boolean mentions(String word) { return fmt != null && (fmt.contains(word) || prefix != null && prefix.contains(word)); }

    /** The text; null when no reason is set. */
    String format() {
        if (fmt == null) return null;
        String f = prefix == null ? fmt : prefix + fmt;
        if (n == 0) return f;
        Object[] args = new Object[n];
        for (int k = 0; k < n; k++) args[k] = kind[k] == INT ? (Object) (long) num[k] : kind[k] == DOUBLE ? (Object) num[k] : text[k];
        return String.format(Locale.ROOT, f, args);
    }

    @Override public String toString() { return String.valueOf(format()); }
}

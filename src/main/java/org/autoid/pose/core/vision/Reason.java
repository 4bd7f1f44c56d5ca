package org.autoid.pose.core.vision;

import java.util.Locale;

/**
 * Why a reading or a candidate failed, kept as a constant prefix, a format and its arguments and
 * formatted only when someone asks ({@link #format}): a failure on a frame's path allocates
 * nothing (issue 16), and most failures are never read (a candidate tried again, a rejection past
 * the cap, a reusable result without reasons). Arguments are added in order, as numbers or
 * constant strings ({@link #i}, {@link #d}, {@link #s}); the text is what
 * {@code String.format(Locale.ROOT, prefix + format, args)} gives, or the format itself without
 * arguments. Further parts ({@link #and}) are formatted the same way and appended: a reason joined
 * to another's. Not thread-safe: one per stage object.
 */
final class Reason {
    private static final int MAX_ARGS = 16, MAX_PARTS = 4, INT = 0, DOUBLE = 1, TEXT = 2;
    private String prefix;
    /** Per part: its format, the literal text before it, and the end of its arguments. */
    private final String[] fmt = new String[MAX_PARTS], sep = new String[MAX_PARTS];
    private final int[] end = new int[MAX_PARTS];
    private int parts, n;
    private final int[] kind = new int[MAX_ARGS];
    private final double[] num = new double[MAX_ARGS];
    private final String[] text = new String[MAX_ARGS];

    /** A new reason {@code fmt} (no prefix, no arguments yet). */
    Reason of(String fmt) {
        prefix = null; n = 0; parts = 0;
        return part("", fmt);
    }

    private Reason part(String sep, String fmt) {
        if (parts == MAX_PARTS) throw new IllegalStateException("a reason has " + MAX_PARTS + " parts at most");
        this.sep[parts] = sep; this.fmt[parts] = fmt; end[parts] = n;
        parts++;
        return this;
    }

    private Reason arg(int k, double v, String t) {
        kind[n] = k; num[n] = v; text[n] = t;
        end[parts - 1] = ++n;
        return this;
    }

    /** The next argument, an integer (for %d). */
    Reason i(long v) { return arg(INT, v, null); }

    /** The next argument, a number (for %f). */
    Reason d(double v) { return arg(DOUBLE, v, null); }

    /** The next argument, a string kept by reference (for %s). */
    Reason s(String v) { return arg(TEXT, 0, v); }

    /** A further part, the format {@code fmt} whose arguments follow. */
    Reason and(String fmt) { return part("", fmt); }

    /** Further parts: {@code sep} (literal text) and then {@code r}'s text (r without a prefix). */
    Reason and(String sep, Reason r) {
        if (r.prefix != null || r.parts == 0) throw new IllegalArgumentException("a reason without a prefix expected");
        int from = 0;
        for (int p = 0; p < r.parts; p++) {
            part(p == 0 ? sep : r.sep[p], r.fmt[p]);
            for (int k = from; k < r.end[p]; k++) arg(r.kind[k], r.num[k], r.text[k]);
            from = r.end[p];
        }
        return this;
    }

    /** Copies {@code r} (its text, not linked to it); null → no reason. */
    Reason copy(Reason r) {
        if (r == null) { clear(); return this; }
        prefix = r.prefix; parts = r.parts; n = r.n;
        for (int p = 0; p < parts; p++) { fmt[p] = r.fmt[p]; sep[p] = r.sep[p]; end[p] = r.end[p]; }
        for (int k = 0; k < n; k++) { kind[k] = r.kind[k]; num[k] = r.num[k]; text[k] = r.text[k]; }
        return this;
    }

    /** Copies {@code r} (a reason without a prefix) after {@code prefix}. */
    Reason copy(String prefix, Reason r) {
        if (r != null && r.prefix != null) throw new IllegalArgumentException("a reason without a prefix expected");
        copy(r);
        if (parts > 0) this.prefix = prefix;
        return this;
    }

    void clear() { prefix = null; parts = 0; n = 0; }

    boolean isSet() { return parts > 0; }

    /** Whether the text starts with {@code s} (a prefix, or the start of the first format before its first argument). */
    boolean startsWith(String s) { return prefix != null ? prefix.startsWith(s) : parts > 0 && fmt[0].startsWith(s); }

    /** Whether the text contains {@code word} (a word of the prefix or a format, not of an argument). */
    boolean mentions(String word) {
        if (prefix != null && prefix.contains(word)) return true;
        for (int p = 0; p < parts; p++) if (fmt[p].contains(word)) return true;
        return false;
    }

    /** The text; null when no reason is set. */
    String format() {
        if (parts == 0) return null;
        String out = null;
        for (int p = 0, from = 0; p < parts; from = end[p], p++) {
            String f = p == 0 && prefix != null ? prefix + fmt[p] : fmt[p];
            String t = from == end[p] ? f : String.format(Locale.ROOT, f, args(from, end[p]));
            out = out == null ? t : out + sep[p] + t;
        }
        return out;
    }

    private Object[] args(int from, int to) {
        Object[] a = new Object[to - from];
        for (int k = from; k < to; k++) a[k - from] = kind[k] == INT ? (Object) (long) num[k] : kind[k] == DOUBLE ? (Object) num[k] : text[k];
        return a;
    }

    @Override public String toString() { return String.valueOf(format()); }
}

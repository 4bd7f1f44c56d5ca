package org.autoid.pose.core.autoid;

import java.util.Optional;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import java.util.regex.PatternSyntaxException;

/**
 * A NAPTR substitution expression {@code delim ere delim repl delim flags} (RFC 3402 §3.2), e.g.
 * {@code !^.*$!http://pml.example.com/pml/12345.xml!}. The delimiter is the first character; the
 * only flag is {@code i}; {@code \1}..{@code \9} in the replacement are back-references.
 */
public final class NaptrRegexp {
    private final Pattern pattern;
    private final String replacement;
    private final String text;

    private NaptrRegexp(Pattern pattern, String replacement, String text) {
        this.pattern = pattern;
        this.replacement = replacement;
        this.text = text;
    }

    /** @throws IllegalArgumentException naming what is malformed */
    public static NaptrRegexp parse(String text) {
        if (text == null || text.isEmpty()) throw new IllegalArgumentException("empty regexp");
        char delim = text.charAt(0);
        // RFC 3402: delim-char is any non-digit, non-flag character other than backslash.
        if (Character.isDigit(delim) || delim == '\\' || delim == 'i') {
            throw new IllegalArgumentException("regexp delimiter '" + delim + "' is not allowed");
        }
        StringBuilder ere = new StringBuilder(), repl = new StringBuilder();
        StringBuilder current = ere;
        int field = 0, i = 1;
        for (; i < text.length() && field < 2; i++) {
            char c = text.charAt(i);
            if (c == '\\' && i + 1 < text.length()) {
                char n = text.charAt(++i);
                if (n == delim) current.append(n); else current.append('\\').append(n);
            } else if (c == delim) {
                field++;
                current = repl;
            } else {
                current.append(c);
            }
        }
        if (field < 2) throw new IllegalArgumentException("regexp needs three '" + delim + "' delimiters");
        String flags = text.substring(i);
        if (!flags.isEmpty() && !flags.equals("i")) throw new IllegalArgumentException("unknown regexp flags '" + flags + "'");
        Pattern p;
        try {
            p = Pattern.compile(ere.toString(), flags.equals("i") ? Pattern.CASE_INSENSITIVE : 0);
        } catch (PatternSyntaxException e) {
            throw new IllegalArgumentException("bad regular expression '" + ere + "': " + e.getDescription());
        }
        checkBackReferences(repl.toString(), p.matcher("").groupCount());
        return new NaptrRegexp(p, repl.toString(), text);
    }

    private static void checkBackReferences(String repl, int groups) {
        for (int i = 0; i + 1 < repl.length(); i++) {
            if (repl.charAt(i) == '\\') {
                char n = repl.charAt(++i);
                if (Character.isDigit(n) && n - '0' > groups) {
                    throw new IllegalArgumentException("back-reference \\" + n + " but the pattern has " + groups + " group(s)");
                }
            }
        }
    }

    /** The first match in {@code aus} replaced (sed-like), or empty when the pattern does not match. */
    public Optional<String> apply(String aus) {
        Matcher m = pattern.matcher(aus);
        if (!m.find()) return Optional.empty();
        StringBuilder out = new StringBuilder(aus.substring(0, m.start()));
        for (int i = 0; i < replacement.length(); i++) {
            char c = replacement.charAt(i);
            if (c == '\\' && i + 1 < replacement.length()) {
                char n = replacement.charAt(++i);
                if (Character.isDigit(n)) {
                    String g = m.group(n - '0');
                    out.append(g == null ? "" : g);
                } else {
                    out.append(n);
                }
            } else {
                out.append(c);
            }
        }
        return Optional.of(out.append(aus.substring(m.end())).toString());
    }

    @Override public String toString() { return text; }
}

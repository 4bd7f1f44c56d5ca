package org.autoid.pose.adapter.reader;

import java.util.Optional;
import java.util.Set;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

/**
 * Classifies one reader line. Pure logic, no I/O.
 *
 * <p>Tag lines: BRI prints a tag's EPC as {@code H} + hex; the driver asks with
 * {@code READ ANT,EPCID}, whose fields come back space-separated in the order asked
 * ({@code 1 H3005FB63AC1F3681EC880468}). Plain {@code READ} gives {@code H3005...} alone, and
 * {@code READ EPCID,ANT} gives {@code H3005... 1}; all three are understood. Anything with more
 * fields or literals is {@link BriLine.Text}. EPCs must be an even number of hex digits.
 */
public final class BriReplyParser {

    /** BRI's error replies (manual: ERR syntax, RDERR/WRERR read/write, PVERR/PWERR ..., MEMOVRN). */
    public static final Set<String> ERROR_CODES =
            Set.of("ERR", "RDERR", "WRERR", "PVERR", "PWERR", "CKERR", "MERR", "ADERR", "MEMOVRN");

    private static final Pattern ANT_FIRST = Pattern.compile("(\\d{1,3})[ \\t]+H([0-9A-Fa-f]+)");
    private static final Pattern ANT_LAST = Pattern.compile("H([0-9A-Fa-f]+)(?:[ \\t]+(\\d{1,3}))?");

    private BriReplyParser() {}

    public static BriLine parse(String rawLine) {
        String line = rawLine.strip();
        if (line.equals("OK>")) return new BriLine.Prompt();
        if (line.startsWith("EVT:")) return event(line.substring(4).strip());
        if (line.equals("NOTAG")) return new BriLine.NoTag();
        if (ERROR_CODES.contains(line)) return new BriLine.Error(line);
        Optional<BriLine.Tag> tag = tag(line);
        if (tag.isPresent()) return tag.get();
        return new BriLine.Text(line);
    }

    /** Parses the tag fields of a line ({@code 1 H3005...}, {@code H3005...}, {@code H3005... 1}). */
    public static Optional<BriLine.Tag> tag(String line) {
        Matcher m = ANT_FIRST.matcher(line);
        if (m.matches()) return tag(m.group(2), m.group(1));
        m = ANT_LAST.matcher(line);
        if (m.matches()) return tag(m.group(1), m.group(2));
        return Optional.empty();
    }

    private static Optional<BriLine.Tag> tag(String hex, String antenna) {
        if (hex.length() % 2 != 0 || hex.length() > 128) return Optional.empty();
        int ant = antenna == null ? 0 : Integer.parseInt(antenna);
        return Optional.of(new BriLine.Tag(TagRead.normalize(hex), ant));
    }

    private static BriLine.Event event(String rest) {
        // "EVT:TAG H30...", "EVT:TRIGGER name GPIO n", "EVT: ANTENNA FAULT 2" (the manual shows both spacings)
        int sp = rest.indexOf(' ');
        String type = sp < 0 ? rest : rest.substring(0, sp);
        String body = sp < 0 ? "" : rest.substring(sp + 1).strip();
        Optional<BriLine.Tag> tag = type.equals("TAG") ? tag(body) : Optional.empty();
        return new BriLine.Event(type, body, tag);
    }
}

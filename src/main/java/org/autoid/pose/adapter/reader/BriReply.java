package org.autoid.pose.adapter.reader;

import java.util.List;
import java.util.Optional;

/** The lines of one reply, before its {@code OK>}, with {@code EVT:} lines already taken out. */
public record BriReply(String command, List<BriLine> lines) {
    public BriReply {
        lines = List.copyOf(lines);
    }

    public Optional<String> error() {
        return lines.stream().filter(l -> l instanceof BriLine.Error)
                .map(l -> ((BriLine.Error) l).code()).findFirst();
    }

    /** The reply's lines as text (for VER and ATTRIB read-back). */
    public List<String> texts() {
        return lines.stream().map(BriReply::text).toList();
    }

    static String text(BriLine l) {
        if (l instanceof BriLine.Text t) return t.text();
        if (l instanceof BriLine.Tag t) return (t.antenna() > 0 ? t.antenna() + " " : "") + "H" + t.epcHex();
        if (l instanceof BriLine.NoTag) return "NOTAG";
        if (l instanceof BriLine.Error e) return e.code();
        if (l instanceof BriLine.Event e) return e.raw();
        return "OK>";
    }
}

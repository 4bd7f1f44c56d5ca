package org.autoid.pose.adapter.reader;

import java.util.Optional;

/** A reader line, classified by {@link BriReplyParser}. */
public sealed interface BriLine {

    /** {@code OK>}: the end of every reply. */
    record Prompt() implements BriLine {}

    /** {@code H<hex>}, {@code <ant> H<hex>} or {@code H<hex> <ant>}; antenna 0 when absent. */
    record Tag(String epcHex, int antenna) implements BriLine {}

    /** {@code NOTAG}: no tag in the field (only sent when {@code NOTAGRPT=ON}). */
    record NoTag() implements BriLine {}

    /** One of BRI's error replies. */
    record Error(String code) implements BriLine {}

    /** {@code EVT:<type> ...}, asynchronous; {@code tag} is set for a parsable {@code EVT:TAG}. */
    record Event(String type, String body, Optional<Tag> tag) implements BriLine {
        public String raw() {
            return "EVT:" + type + (body.isEmpty() ? "" : " " + body);
        }
    }

    /** Anything else: {@code VER} lines, {@code NAME=VALUE} from {@code ATTRIB NAME}, or garbage. */
    record Text(String text) implements BriLine {}
}

package org.autoid.pose.core.track;

import java.util.List;

/**
 * The binder's answer for one frame: one {@link TagBinding} per EPC with a known box, in field order, and the events of this frame.
 *
 * @param awaitsRead a read now would decide something a rule is waiting on: a track in view appeared after the last read
 *                   (its box's tag, if any, is not known to be in the field yet) or a binding is held until a read after
 *                   its re-acquisition. A live station asks the reader for a read at once instead of waiting for the next
 *                   poll (docs/station.md, "A read on sight").
 */
public record BinderFrame(List<TagBinding> tags, List<BindingEvent> events, boolean awaitsRead) {
    public BinderFrame {
        tags = List.copyOf(tags);
        events = List.copyOf(events);
    }

    public BinderFrame(List<TagBinding> tags, List<BindingEvent> events) {
        this(tags, events, false);
    }

    public TagBinding tag(String epc) {
        for (TagBinding b : tags) if (b.epc().equals(epc)) return b;
        return null;
    }

    /** The EPC bound to this track, or null. */
    public TagBinding byTrack(long trackId) {
        for (TagBinding b : tags) if (b.trackId() == trackId) return b;
        return null;
    }
}

package org.autoid.pose.core.track;

import java.util.List;

/** The binder's answer for one frame: one {@link TagBinding} per EPC with a known box, in field order, and the events of this frame. */
public record BinderFrame(List<TagBinding> tags, List<BindingEvent> events) {
    public BinderFrame {
        tags = List.copyOf(tags);
        events = List.copyOf(events);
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

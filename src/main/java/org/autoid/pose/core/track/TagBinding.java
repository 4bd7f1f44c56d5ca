package org.autoid.pose.core.track;

import java.util.List;

/**
 * Where one EPC stands after a frame: bound to {@code trackId} by {@code rule}, or unbound
 * ({@code trackId} -1, {@code rule} null) with {@code candidates} (the unbound live tracks that
 * fit it) and {@code reason} (which tracks, which rule failed). {@code held}: bound, but carried
 * across a loss (re-acquired or reborn) after the last read, so no pose is given until a read shows
 * no new tag of its class: the marker might be a box just put where the lost one was.
 */
public record TagBinding(String epc, long trackId, BindingRule rule, boolean held, List<Long> candidates, String reason) {
    public TagBinding {
        candidates = List.copyOf(candidates);
    }

    public boolean bound() {
        return trackId >= 0;
    }

    /** Bound and not held: the track's pose is this EPC's. */
    public boolean reportable() {
        return trackId >= 0 && !held;
    }
}

package org.autoid.pose.core.track;

import java.util.List;

/**
 * Where one EPC stands after a frame: bound to {@code trackId} by {@code rule}, or unbound
 * ({@code trackId} -1, {@code rule} null) with {@code candidates} (the unbound live tracks that
 * fit it) and {@code reason} (which tracks, which rule failed).
 */
public record TagBinding(String epc, long trackId, BindingRule rule, List<Long> candidates, String reason) {
    public TagBinding {
        candidates = List.copyOf(candidates);
    }

    public boolean bound() {
        return trackId >= 0;
    }
}

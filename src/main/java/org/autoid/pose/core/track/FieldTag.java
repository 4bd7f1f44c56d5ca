package org.autoid.pose.core.track;

import org.autoid.pose.core.geometry.BoxDimensions;

import java.util.Set;

/**
 * An EPC in the reader's field as the binder sees it: its box class (the PML's dimensions, null
 * while its lookup is not done), when it arrived, and on which antennas the last successful read
 * saw it and when (seconds, the frames' clock).
 */
public record FieldTag(String epc, BoxDimensions box, double arrivedAt, Set<Integer> antennas, double readAt) {
    public FieldTag {
        antennas = Set.copyOf(antennas);
    }

    public static FieldTag of(String epc, BoxDimensions box, double arrivedAt) {
        return new FieldTag(epc, box, arrivedAt, Set.of(), arrivedAt);
    }
}

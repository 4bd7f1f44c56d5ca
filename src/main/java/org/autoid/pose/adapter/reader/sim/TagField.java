package org.autoid.pose.adapter.reader.sim;

import java.util.ArrayList;
import java.util.Collection;
import java.util.List;

/** The tags in front of the simulated reader; shared by all connections, changed live by the station or GUI. */
public final class TagField {
    private volatile List<SimTag> tags = List.of();

    public void setTags(Collection<SimTag> newTags) {
        tags = List.copyOf(newTags);
    }

    /** Puts a tag in front of its antenna (replacing the same EPC on the same antenna). */
    public synchronized void add(SimTag tag) {
        List<SimTag> t = new ArrayList<>(tags);
        t.removeIf(x -> x.epcHex().equals(tag.epcHex()) && x.antenna() == tag.antenna());
        t.add(tag);
        tags = List.copyOf(t);
    }

    public synchronized void remove(String epcHex) {
        List<SimTag> t = new ArrayList<>(tags);
        t.removeIf(x -> x.epcHex().equalsIgnoreCase(epcHex));
        tags = List.copyOf(t);
    }

    public List<SimTag> all() {
        return tags;
    }

    /**
     * Tags in the field at {@code nowMs} on one of {@code antennas}: one entry per EPC and antenna, so
     * a tag in front of two antennas (a box where two antennas' zones overlap) is reported by both,
     * each line with its own {@code ANT} field.
     */
    public List<SimTag> visible(long nowMs, Collection<Integer> antennas) {
        List<SimTag> out = new ArrayList<>();
        for (SimTag t : tags) {
            if (t.inFieldAt(nowMs) && antennas.contains(t.antenna())
                    && out.stream().noneMatch(o -> o.epcHex().equals(t.epcHex()) && o.antenna() == t.antenna())) {
                out.add(t);
            }
        }
        return out;
    }
}

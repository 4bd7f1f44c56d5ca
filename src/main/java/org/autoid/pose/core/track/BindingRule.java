package org.autoid.pose.core.track;

/** The rule that bound an EPC to a track: the pose line's {@code bound_by}. */
public enum BindingRule {
    /** Only one EPC in the field fits the track's module, and only one track fits that EPC. */
    MODULE("module"),
    /** The tag arrived within the window of the birth of exactly one unbound fitting track, with no other candidate. */
    ARRIVAL("arrival"),
    /** The tag was read only on antennas whose zones hold exactly one unbound fitting track. */
    ZONE("zone");

    public final String word;

    BindingRule(String word) {
        this.word = word;
    }
}

package org.autoid.pose.core.track;

/** An EPC bound to or unbound from a track; {@code rule} is the binding's rule (also on unbinding), {@code reason} says why. */
public record BindingEvent(double time, Kind kind, String epc, long trackId, BindingRule rule, String reason) {
    public enum Kind { BOUND, UNBOUND }
}

package org.autoid.pose.app.gui.model;

import org.autoid.pose.station.TagResult;

import java.util.Locale;

/**
 * One row of the Tracks panel (issue 13): a tag in the reader's field this frame, the table track
 * its pose comes from, and the rule that bound them ({@code module}, {@code arrival}, {@code zone})
 * or why there is no binding (the result's status and message, e.g. {@code ambiguous: …}).
 *
 * @param epc     the EPC as a pure-identity URI (or the reader's hex)
 * @param label   the short form the live overlay writes beside the marker
 * @param trackId the track, -1 for none
 * @param binding {@code bound by RULE}, or the status and reason when unbound
 * @param bound   whether an EPC–track binding holds
 */
public record TrackRow(String epc, String label, long trackId, String binding, boolean bound) {

    public static TrackRow of(TagResult r) {
        boolean bound = r.boundBy() != null && r.trackId() >= 0;
        String why = r.status().word + (r.message().isEmpty() ? "" : ": " + r.message());
        String binding = bound ? "bound by " + r.boundBy() + (r.status() == TagResult.Status.OK ? "" : " (" + why + ")") : why;
        return new TrackRow(r.epcText(), shortEpc(r), r.trackId(), binding, bound);
    }

    /** The track as the panel and the overlay write it. */
    public String trackText() { return trackId >= 0 ? "track " + trackId : "no track"; }

    /**
     * The EPC's short form for the overlay: the last two fields of a decoded EPC's pure URI (class or
     * item reference and serial, e.g. {@code 12345.1}), else the hex's last 6 digits.
     */
    public static String shortEpc(TagResult r) {
        if (r.epc().isPresent()) {
            String uri = r.epcText();
            String body = uri.substring(uri.lastIndexOf(':') + 1);
            String[] f = body.split("\\.");
            return f.length >= 2 ? f[f.length - 2] + "." + f[f.length - 1] : body;
        }
        String h = r.epcHex().toUpperCase(Locale.ROOT);
        return "…" + h.substring(Math.max(0, h.length() - 6));
    }

    /** Overlay text: short EPC and track. */
    public String overlayText() { return label + " · " + (trackId >= 0 ? "T" + trackId : "no track"); }
}

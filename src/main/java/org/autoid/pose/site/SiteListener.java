package org.autoid.pose.site;

import org.autoid.pose.core.site.Conflict;
import org.autoid.pose.core.site.SitePose;

import java.time.Instant;

/** What the aggregator tells its users (CLI, window, bench), on the MQTT client's thread, in arrival order. */
public interface SiteListener {
    /** An object's new site pose (after fusion). */
    default void objectUpdated(SitePose pose) {}

    /** Two stations disagree about an object beyond 10 mm / 2° / side. */
    default void conflict(Conflict c) {}

    /** A station's status message (online/offline). */
    default void stationState(String station, String state, Instant time, long overflowed) {}

    /** A new (not duplicate) event or tag message was taken: its station, seq and event time. */
    default void accepted(String station, long seq, Instant eventTime, boolean tag) {}

    /** A payload that is not a site message; {@code first} on its topic's first one (later ones are only counted). */
    default void garbage(String topic, String reason, boolean first) {}
}

package org.autoid.pose.station;

/**
 * Receives the station's events, all on the station's one event thread, in order. A listener
 * that takes long holds up later events (the queue is bounded: it eventually slows detection,
 * it never drops an event); a GUI should hand events to its own thread.
 */
@FunctionalInterface
public interface StationListener {
    void onEvent(StationEvent event);
}

package org.autoid.pose.site;

import com.fasterxml.jackson.databind.node.ObjectNode;
import org.autoid.pose.station.FrameEvent;
import org.autoid.pose.station.StationEvent;
import org.autoid.pose.station.StationJson;
import org.autoid.pose.station.StationListener;
import org.autoid.pose.station.TagArrivedEvent;
import org.autoid.pose.station.TagDepartedEvent;

/**
 * The live station's events onto the site: every frame outcome (one message per JSON line, as
 * the station prints them) on {@code events}, arrivals and departures on {@code tags}. Runs on
 * the station's event thread and never waits for the broker (the outbox queues).
 */
public final class StationPublisher implements StationListener {
    private final StationLink link;
    private final double moduleTolerance;

    public StationPublisher(StationLink link, double moduleTolerance) {
        this.link = link;
        this.moduleTolerance = moduleTolerance;
    }

    @Override
    public void onEvent(StationEvent e) {
        if (e instanceof FrameEvent f) {
            for (ObjectNode line : StationJson.lines(f, moduleTolerance)) link.publishEvent(line);
        } else if (e instanceof TagArrivedEvent a) {
            link.publishTag("arrival", a.tag().epcHex(), a.tag().antenna(), a.tag().time());
        } else if (e instanceof TagDepartedEvent d) {
            link.publishTag("departure", d.lastSeen().epcHex(), d.lastSeen().antenna(), d.time());
        }
    }
}

package org.autoid.pose.site;

import org.autoid.pose.adapter.mqtt.MqttUrl;
import org.autoid.pose.core.site.SiteTransform;

import java.nio.file.Path;
import java.time.Instant;
import java.util.ArrayList;

/** A station in its own process (for the Last Will test: the test kills it). Args: URL SITE STATION DIR. */
public final class StationProcessMain {
    public static void main(String[] args) throws Exception {
        StationLink s = SiteTesting.station(MqttUrl.parse(args[0]), args[1], args[2], Path.of(args[3]), SiteTransform.IDENTITY,
                new java.util.concurrent.CopyOnWriteArrayList<>());
        s.start();
        while (true) {
            s.publishEvent(SiteTesting.okLine("urn:epc:id:gid:95100000.12345.1", 0.05, 0, 10, 1, 0.9, Instant.now()));
            Thread.sleep(50);
        }
    }
}

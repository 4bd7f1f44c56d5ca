package org.autoid.pose.app.cli;

import org.autoid.pose.app.cli.options.MqttStationOptions;
import org.autoid.pose.app.cli.options.UsageErrors;
import org.autoid.pose.site.StationLink;
import org.autoid.pose.site.StationPublisher;
import org.autoid.pose.station.Station;
import picocli.CommandLine.Model.CommandSpec;

import java.io.IOException;
import java.io.PrintWriter;

/** {@code pose station --mqtt URL ...} (issue 14): the station's events onto the site, as one more listener of the station. */
final class SiteUplink {
    private SiteUplink() {}

    /** Null without {@code --mqtt}; else the started link, the station's events already wired to it. */
    static StationLink open(MqttStationOptions o, Station st, CommandSpec spec, PrintWriter err, boolean quiet) {
        if (!o.mqtt.given()) return null;
        StationLink.Config cfg;
        try {
            cfg = o.config(System.getenv());
        } catch (IOException | IllegalArgumentException e) {
            throw UsageErrors.of(spec, e.getMessage());
        }
        StationLink link = new StationLink(cfg, line -> {
            if (quiet && !line.contains("dropped")) return; // overflow is always reported
            synchronized (err) {
                err.println("pose station: mqtt: " + line);
                err.flush();
            }
        });
        st.addListener(new StationPublisher(link, st.config().moduleTolerance()));
        link.start();
        return link;
    }
}

package org.autoid.pose.app.cli.options;

import org.autoid.pose.adapter.mqtt.SeqFile;
import org.autoid.pose.core.site.SiteTransform;
import org.autoid.pose.site.StationLink;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;

import java.io.IOException;
import java.net.InetAddress;
import java.nio.file.Path;
import java.util.Map;

/**
 * The station's side of the site (issue 14), with {@link MqttOptions}: {@code --station-id},
 * {@code --site-pose X,Y,YAW_DEG}, {@code --mqtt-queue N}, {@code --seq-file FILE}. Only used when
 * {@code --mqtt} is given.
 */
public final class MqttStationOptions {
    @Mixin public MqttOptions mqtt = new MqttOptions();

    @Option(names = "--station-id", paramLabel = "ID", description = "This station's id on the site (default: the host name).")
    String stationId;

    @Option(names = "--site-pose", paramLabel = "X,Y,YAW_DEG", defaultValue = "0,0,0",
            description = "Where this station's table frame lies on the site: metres, metres, degrees (default ${DEFAULT-VALUE}).")
    String sitePose;

    @Option(names = "--mqtt-queue", paramLabel = "N", defaultValue = "" + StationLink.DEFAULT_QUEUE,
            description = "Messages kept while the broker is unreachable (default ${DEFAULT-VALUE}, 4.5 min at 30 frames/s); the oldest are dropped and counted beyond.")
    int queue;

    @Option(names = "--seq-file", paramLabel = "FILE",
            description = "Where the station's message seq survives restarts (default ~/.pose/mqtt/SITE/ID.seq).")
    Path seqFile;

    public String stationId() {
        if (stationId != null) return stationId;
        try {
            return InetAddress.getLocalHost().getHostName().replaceAll("[/+#]", "_");
        } catch (IOException e) {
            return "station";
        }
    }

    public SiteTransform sitePose() {
        return SiteTransform.parse(sitePose);
    }

    /** The station's link configuration (opens the seq file); the broker must be given. */
    public StationLink.Config config(Map<String, String> env) throws IOException {
        String site = mqtt.site(), id = stationId();
        Path seq = seqFile != null ? seqFile : Path.of(System.getProperty("user.home"), ".pose", "mqtt", site, id + ".seq");
        return new StationLink.Config(mqtt.url(), mqtt.credentials(env), mqtt.version(), site, id, sitePose(), queue,
                SeqFile.open(seq, 1024), null, null, 0);
    }
}

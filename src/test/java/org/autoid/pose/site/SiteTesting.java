package org.autoid.pose.site;

import com.fasterxml.jackson.databind.node.ObjectNode;
import org.autoid.pose.adapter.mqtt.MqttLink;
import org.autoid.pose.adapter.mqtt.MqttUrl;
import org.autoid.pose.adapter.mqtt.SeqFile;

import java.io.IOException;
import java.nio.file.Path;
import java.time.Duration;
import java.time.Instant;
import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.function.BooleanSupplier;

import static org.assertj.core.api.Assertions.fail;

/** Helpers shared by the site's tests. */
final class SiteTesting {
    private SiteTesting() {}

    /** Waits for a condition with a generous deadline (the machine is loaded). */
    static void await(String what, BooleanSupplier c) throws InterruptedException {
        long end = System.nanoTime() + Duration.ofSeconds(60).toNanos();
        while (!c.getAsBoolean()) {
            if (System.nanoTime() > end) fail("not within 60 s: " + what);
            Thread.sleep(20);
        }
    }

    /** A frame outcome line as the station prints it (StationJson's keys), an ok pose in the table frame. */
    static ObjectNode okLine(String epc, double x, double y, double yaw, int side, double quality, Instant time) {
        ObjectNode o = SiteMessages.MAPPER.createObjectNode();
        o.put("image", "sim#1");
        o.put("status", "ok");
        o.putNull("message");
        o.put("epc", epc);
        o.put("side_up", side);
        o.put("side_down", side % 2 == 1 ? side + 1 : side - 1);
        o.put("x_m", x);
        o.put("y_m", y);
        o.put("z_m", 0.025);
        o.put("yaw_deg", yaw);
        o.put("quality", quality);
        o.put("frame_seq", 1);
        o.put("time", time.toString());
        o.put("latency_ms", 3.0);
        o.put("tags", 1);
        return o;
    }

    static StationLink station(MqttUrl url, String site, String id, Path dir, org.autoid.pose.core.site.SiteTransform pose,
                               List<String> log) throws IOException {
        StationLink.Config c = new StationLink.Config(url, null, MqttLink.Version.V5, site, id, pose, StationLink.DEFAULT_QUEUE,
                SeqFile.open(dir.resolve(id + ".seq"), 64), null, null, 0);
        return new StationLink(c, log::add);
    }

    /** Collects every message on a filter. */
    static final class Sniffer implements AutoCloseable {
        final List<MqttLink.Message> got = new CopyOnWriteArrayList<>();
        final MqttLink link;

        Sniffer(MqttUrl url, String filter, String id) throws InterruptedException {
            link = new MqttLink(MqttLink.Options.of(url, id), got::add);
            link.subscribe(filter);
            link.start();
            if (!link.awaitConnected(Duration.ofSeconds(60))) fail("sniffer did not connect");
        }

        List<ObjectNode> json(String topic) {
            return got.stream().filter(m -> m.topic().equals(topic)).map(m -> {
                try {
                    return SiteMessages.parse(m.payload());
                } catch (SiteMessages.Garbage g) {
                    throw new AssertionError(g);
                }
            }).toList();
        }

        @Override
        public void close() {
            link.close();
        }
    }
}

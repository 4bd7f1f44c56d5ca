package org.autoid.pose.site;

import org.autoid.pose.adapter.mqtt.MosquittoBroker;
import org.autoid.pose.adapter.mqtt.MqttCredentials;
import org.autoid.pose.adapter.mqtt.MqttLink;
import org.autoid.pose.adapter.mqtt.SeqFile;
import org.autoid.pose.core.site.SiteTransform;
import org.autoid.pose.testing.Mosquitto;
import org.autoid.pose.testing.Tools;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.time.Instant;
import java.util.List;
import java.util.Map;
import java.util.concurrent.CopyOnWriteArrayList;

import static org.assertj.core.api.Assertions.assertThat;
import static org.autoid.pose.site.SiteTesting.await;
import static org.autoid.pose.site.SiteTesting.okLine;

/** A broker with a password file: the right credentials (from a file or the environment) get in, wrong ones do not, and no log line shows a password. */
class SiteCredentialsTest {
    @TempDir Path dir;

    @Test
    void credentialsFromAFileGetInWrongOnesDoNotAndNothingLogsThePassword() throws Exception {
        Path passwd = dir.resolve("passwd");
        Process p = new ProcessBuilder(Tools.requireTool("mosquitto_passwd").toString(), "-c", "-b", passwd.toString(), "station1",
                "s3cret-Pa55").redirectErrorStream(true).start();
        assertThat(p.waitFor()).isZero();
        MosquittoBroker broker = Mosquitto.start(dir.resolve("broker"), passwd);
        List<String> log = new CopyOnWriteArrayList<>();
        try {
            Path file = dir.resolve("cred");
            Files.writeString(file, "station1\ns3cret-Pa55\n");
            MqttCredentials good = MqttCredentials.fromFile(file);
            assertThat(good.toString()).doesNotContain("s3cret");

            SiteAggregator agg = new SiteAggregator(SiteAggregator.Config.of(broker.url(), "secure").withCredentials(
                    MqttCredentials.fromEnvironment(Map.of("POSE_MQTT_USERNAME", "station1", "POSE_MQTT_PASSWORD", "s3cret-Pa55")).orElseThrow()),
                    log::add);
            List<String> got = new CopyOnWriteArrayList<>();
            agg.addListener(new SiteListener() {
                @Override
                public void accepted(String station, long seq, Instant t, boolean tag) {
                    got.add(station);
                }
            });
            agg.start();
            assertThat(agg.link().awaitConnected(Duration.ofSeconds(60))).isTrue();

            StationLink ok = new StationLink(new StationLink.Config(broker.url(), good, MqttLink.Version.V5, "secure", "s1",
                    SiteTransform.IDENTITY, 100, SeqFile.open(dir.resolve("s1.seq"), 8), null, null, 0), log::add);
            ok.start();
            ok.publishEvent(okLine("urn:epc:id:gid:95100000.12345.1", 0.05, 0, 0, 1, 0.9, Instant.now()));
            await("delivered with the right password", () -> got.contains("s1"));

            StationLink bad = new StationLink(new StationLink.Config(broker.url(), new MqttCredentials("station1", "wrong-pw".getBytes()),
                    MqttLink.Version.V5, "secure", "s2", SiteTransform.IDENTITY, 100, SeqFile.open(dir.resolve("s2.seq"), 8), null, null, 0),
                    log::add);
            bad.start();
            bad.publishEvent(okLine("urn:epc:id:gid:95100000.12345.1", 0.05, 0, 0, 1, 0.9, Instant.now()));
            await("the refusal reported", () -> log.stream().anyMatch(l -> l.contains("unreachable") && l.contains("NOT_AUTHORIZED")
                    || l.contains("unreachable") && l.contains("BAD_USER_NAME_OR_PASSWORD")));
            assertThat(bad.link().isConnected()).isFalse();
            assertThat(bad.stats().acked()).isZero();
            assertThat(got).doesNotContain("s2");
            assertThat(log).noneMatch(l -> l.contains("s3cret") || l.contains("wrong-pw"));
            bad.close(Duration.ofMillis(100));
            ok.close();
            agg.close();
        } finally {
            broker.close();
        }
    }
}

package org.autoid.pose.adapter.mqtt;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Map;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

class MqttPartsTest {
    @TempDir Path dir;

    @Test
    void seqsStrictlyIncreaseAndAreNeverReusedAcrossRestarts() throws Exception {
        Path f = dir.resolve("sub/st.seq");
        SeqFile a = SeqFile.open(f, 10);
        long last = 0;
        for (int i = 0; i < 25; i++) {
            long s = a.next();
            assertThat(s).isGreaterThan(last);
            last = s;
        }
        // a "crash": reopened without closing
        SeqFile b = SeqFile.open(f, 10);
        assertThat(b.next()).isGreaterThan(last);
        Files.writeString(f, "garbage");
        assertThatThrownBy(() -> SeqFile.open(f, 10)).hasMessageContaining("does not hold a number");
    }

    @Test
    void topicsAreTheIssuesAndNamesAreChecked() {
        SiteTopics t = new SiteTopics("hall-3");
        assertThat(t.status("s1")).isEqualTo("pose/v1/hall-3/stations/s1/status");
        assertThat(t.events("s1")).isEqualTo("pose/v1/hall-3/stations/s1/events");
        assertThat(t.tags("s1")).isEqualTo("pose/v1/hall-3/stations/s1/tags");
        assertThat(t.object("urn:epc:id:gid:95100000.12345.1")).isEqualTo("pose/v1/hall-3/objects/urn:epc:id:gid:95100000.12345.1");
        assertThat(t.parse("pose/v1/hall-3/stations/s1/events").orElseThrow()).isEqualTo(new SiteTopics.StationTopic("hall-3", "s1", SiteTopics.Kind.EVENTS));
        assertThat(t.parse("pose/v1/other/stations/s1/events")).isEmpty();
        assertThat(t.parse("pose/v1/hall-3/stations/s1/x")).isEmpty();
        assertThatThrownBy(() -> t.events("a/b")).hasMessageContaining("--station-id");
        assertThatThrownBy(() -> new SiteTopics("#")).hasMessageContaining("--site");
    }

    @Test
    void urlsAndCredentials() throws Exception {
        assertThat(MqttUrl.parse("tcp://broker.local")).isEqualTo(new MqttUrl("broker.local", 1883, false));
        assertThat(MqttUrl.parse("ssl://10.0.0.1:9999")).isEqualTo(new MqttUrl("10.0.0.1", 9999, true));
        assertThatThrownBy(() -> MqttUrl.parse("http://x")).hasMessageContaining("tcp://host:port");
        assertThat(MqttCredentials.fromEnvironment(Map.of())).isEmpty();
        Path f = dir.resolve("c");
        Files.writeString(f, "");
        assertThatThrownBy(() -> MqttCredentials.fromFile(f)).hasMessageContaining("line 1 must be the user name");
        Files.writeString(f, "u\npw\n");
        MqttCredentials c = MqttCredentials.fromFile(f);
        assertThat(c.username()).isEqualTo("u");
        assertThat(new String(c.password())).isEqualTo("pw");
        assertThat(c.toString()).doesNotContain("pw\n").isEqualTo("user u (password given)");
    }
}

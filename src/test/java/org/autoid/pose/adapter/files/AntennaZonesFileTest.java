package org.autoid.pose.adapter.files;

import org.autoid.pose.core.track.AntennaZones;
import org.autoid.pose.core.track.Zone;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

class AntennaZonesFileTest {
    @TempDir
    Path dir;

    @Test
    void circleAndPolygonZones() throws Exception {
        Path f = dir.resolve("zones.json");
        Files.writeString(f, "{\"1\": {\"type\": \"circle\", \"x\": -0.03, \"y\": 0.0, \"radius\": 0.11},"
                + " \"2\": {\"type\": \"polygon\", \"points\": [[0.05, -0.11], [0.22, -0.11], [0.22, 0.11], [0.05, 0.11]]}}");
        AntennaZones z = AntennaZonesFile.read(f);
        assertThat(z.zone(1)).isInstanceOf(Zone.Circle.class);
        assertThat(z.zone(1).contains(0.05, 0)).isTrue();
        assertThat(z.zone(1).contains(0.10, 0)).isFalse();
        assertThat(z.zone(2).contains(0.10, 0.1)).isTrue();
        assertThat(z.zone(2).contains(0.10, 0.12)).isFalse();
        assertThat(z.antennasAt(0.06, 0)).containsExactly(1, 2);
    }

    @Test
    void everyErrorNamesTheFileTheAntennaAndTheKey() {
        assertThatThrownBy(() -> AntennaZonesFile.parse("{\"1\": {\"type\": \"circle\", \"x\": 0, \"y\": 0}}", "z.json"))
                .isInstanceOf(IOException.class).hasMessageContaining("z.json").hasMessageContaining("antenna '1'").hasMessageContaining("'radius'");
        assertThatThrownBy(() -> AntennaZonesFile.parse("{\"5\": {\"type\": \"circle\", \"x\": 0, \"y\": 0, \"radius\": 1}}", "z.json"))
                .hasMessageContaining("antenna '5'").hasMessageContaining("1..4");
        assertThatThrownBy(() -> AntennaZonesFile.parse("{\"2\": {\"type\": \"polygon\", \"points\": [[0, 0], [1, 0]]}}", "z.json"))
                .hasMessageContaining("antenna '2'").hasMessageContaining("at least 3 points");
        assertThatThrownBy(() -> AntennaZonesFile.parse("{\"1\": {\"type\": \"square\"}}", "z.json")).hasMessageContaining("'type'");
        assertThatThrownBy(() -> AntennaZonesFile.parse("{\"1\": {\"type\": \"circle\", \"x\": 0, \"y\": 0, \"radius\": -1}}", "z.json"))
                .hasMessageContaining("radius");
        assertThatThrownBy(() -> AntennaZonesFile.parse("[1]", "z.json")).hasMessageContaining("JSON object");
        assertThatThrownBy(() -> AntennaZonesFile.parse("{", "z.json")).hasMessageContaining("not valid JSON");
    }
}

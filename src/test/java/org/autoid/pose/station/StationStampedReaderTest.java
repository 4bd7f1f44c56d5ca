package org.autoid.pose.station;

import org.autoid.pose.adapter.reader.BriReaderConfig;
import org.autoid.pose.adapter.reader.TagRead;
import org.autoid.pose.adapter.reader.sim.BriSimulator;
import org.autoid.pose.adapter.reader.sim.SimTag;
import org.junit.jupiter.api.Test;

import java.time.Duration;
import java.time.Instant;
import java.util.List;
import java.util.Set;

import static org.assertj.core.api.Assertions.assertThat;

/**
 * The station's reads are stamped with their request (issue 13): the stamp lies before the reader's
 * reply (each tag's read time), so "first seen before the read" means the box was there during it.
 */
class StationStampedReaderTest {
    @Test
    void aReadIsStampedWhenItWasAskedForBeforeItsReply() throws Exception {
        try (BriSimulator sim = new BriSimulator()) {
            sim.setTags(List.of(SimTag.of(SimulatedStation.SAMPLE_EPC_HEX, 1)));
            StampedReader r = new StampedReader(sim.newInProcessReader(BriReaderConfig.defaults().withReplyTimeout(Duration.ofSeconds(5))));
            try {
                assertThat(r.lastRequest()).isNull();
                Instant before = Instant.now();
                Set<TagRead> seen = r.read();
                Instant after = Instant.now();
                assertThat(seen).extracting(TagRead::epcHex).contains(SimulatedStation.SAMPLE_EPC_HEX);
                assertThat(r.lastRequest()).isBetween(before, after);
                for (TagRead t : seen) assertThat(t.time()).isAfterOrEqualTo(r.lastRequest());
            } finally {
                r.close();
            }
        }
    }
}

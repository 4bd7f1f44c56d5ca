package org.autoid.pose.station;

import org.autoid.pose.adapter.reader.TagRead;
import org.junit.jupiter.api.Test;

import java.time.Instant;
import java.util.Set;

import static org.assertj.core.api.Assertions.assertThat;

/** What the poller keeps about the field for the analyzer: the latest arrival among them (issue 16's tracked-frame shortcut). */
class FieldReadsTest {
    private static final String A = "3034257BF7194E4000001A85", B = "3034257BF7194E4000001A86";

    @Test
    void theLatestArrivalIsKeptWhateverOrderTheArrivalsAndReadsComeIn() {
        FieldReads reads = new FieldReads();
        assertThat(reads.lastArrivalAt()).as("none yet").isNull();
        Instant t0 = Instant.parse("2026-12-18T10:00:00Z");
        reads.arrived(new TagRead(A, 1, t0.plusSeconds(5)));
        reads.arrived(new TagRead(B, 2, t0));
        assertThat(reads.lastArrivalAt()).isEqualTo(t0.plusSeconds(5));
        // reads and departures are not arrivals
        reads.read(Set.of(new TagRead(A, 1, t0.plusSeconds(9))), t0.plusSeconds(9));
        reads.departed(B, "reader offline");
        assertThat(reads.lastArrivalAt()).isEqualTo(t0.plusSeconds(5));
        reads.arrived(new TagRead(B, 2, t0.plusSeconds(12)));
        assertThat(reads.lastArrivalAt()).isEqualTo(t0.plusSeconds(12));
        assertThat(reads.arrivedAt(new TagRead(B, 2, t0.plusSeconds(12)))).isEqualTo(t0.plusSeconds(12));
    }
}

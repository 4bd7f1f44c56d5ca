package org.autoid.pose.adapter.reader.sim;

import org.autoid.pose.adapter.reader.BriReader;
import org.autoid.pose.adapter.reader.BriReaderConfig;
import org.autoid.pose.adapter.reader.TagRead;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;

import java.time.Duration;
import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;

import static org.assertj.core.api.Assertions.assertThat;

/** The in-process API the station and GUI use: a reader wired to the simulator without real I/O. */
@Timeout(10)
class BriSimulatorApiTest {
    static final String EPC = "3005FB63AC1F3681EC880468";

    @Test
    void aBoxMovesInAndOutOfTheField() throws Exception {
        try (BriSimulator sim = new BriSimulator();
             BriReader reader = sim.newInProcessReader(BriReaderConfig.defaults().withEventReports(true))) {
            List<TagRead> events = new CopyOnWriteArrayList<>();
            reader.addTagListener(events::add);
            assertThat(reader.read()).isEmpty();
            sim.addTag(SimTag.of(EPC));
            assertThat(reader.read()).extracting(TagRead::epcHex).containsExactly(EPC);
            long deadline = System.nanoTime() + Duration.ofSeconds(3).toNanos();
            while (events.isEmpty() && System.nanoTime() < deadline) reader.listen(Duration.ofMillis(20));
            assertThat(events).extracting(TagRead::epcHex).containsExactly(EPC); // EVT:TAG from REPORT=EVENT
            sim.removeTag(EPC);
            assertThat(reader.read()).isEmpty();
            assertThat(sim.connections()).hasSize(1);
        }
    }

    @Test
    void aTagInFrontOfTwoAntennasIsReportedByEachWithItsAntField() throws Exception {
        try (BriSimulator sim = new BriSimulator();
             BriReader reader = sim.newInProcessReader(BriReaderConfig.defaults().withAntennas(List.of(1, 2, 3)))) {
            sim.setTags(List.of(SimTag.of(EPC, 1), SimTag.of(EPC, 2)));
            assertThat(reader.read()).extracting(TagRead::antenna).containsExactlyInAnyOrder(1, 2);
            assertThat(reader.execute("READ ANT,EPCID").texts()).containsExactly("1 H" + EPC, "2 H" + EPC); // as BRI prints them
            sim.addTag(SimTag.of(EPC, 3));
            assertThat(reader.read()).extracting(TagRead::antenna).containsExactlyInAnyOrder(1, 2, 3);
            sim.setTags(List.of(SimTag.of(EPC, 2)));
            assertThat(reader.read()).singleElement().satisfies(t -> assertThat(t.antenna()).isEqualTo(2));
        }
    }
}

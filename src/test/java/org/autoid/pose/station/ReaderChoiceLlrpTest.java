package org.autoid.pose.station;

import org.autoid.pose.adapter.reader.ConnectionState;
import org.autoid.pose.adapter.reader.TagReader;
import org.autoid.pose.adapter.reader.llrp.LlrpReader;
import org.autoid.pose.adapter.reader.sim.SimTag;
import org.autoid.pose.adapter.reader.sim.llrp.LlrpSimulator;
import org.junit.jupiter.api.Test;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

/** {@link ReaderChoice.Llrp}: the address, its default port, and a reader that really connects. */
class ReaderChoiceLlrpTest {
    @Test
    void addressDefaultsToPort5084AndBadInputIsAnIllegalArgument() {
        ReaderChoice.Llrp c = (ReaderChoice.Llrp) ReaderChoice.llrp("192.168.1.70");
        assertThat(c.address().port()).isEqualTo(5084);
        assertThat(c.address().host()).isEqualTo("192.168.1.70");
        assertThat(c.describe()).isEqualTo("llrp 192.168.1.70");
        assertThat(((ReaderChoice.Llrp) ReaderChoice.llrp("[::1]:15084")).address().port()).isEqualTo(15084);
        try (Owned owned = new Owned()) {
            assertThatThrownBy(() -> ReaderChoice.llrp(" ").open(owned)).isInstanceOf(IllegalArgumentException.class)
                    .hasMessageContaining("LLRP");
            assertThatThrownBy(() -> ReaderChoice.llrp("h:0").open(owned)).isInstanceOf(IllegalArgumentException.class);
        }
    }

    @Test
    void opensAnLlrpReaderThatReadsTheSimulator() throws Exception {
        try (LlrpSimulator sim = new LlrpSimulator(); Owned owned = new Owned()) {
            sim.setTags(java.util.List.of(SimTag.of(SimulatedStation.SAMPLE_EPC_HEX, 1)));
            int port = sim.listenTcp(0).port();
            TagReader r = ReaderChoice.llrp("127.0.0.1:" + port).open(owned);
            try {
                assertThat(r).isInstanceOf(LlrpReader.class);
                ((LlrpReader) r).connect();
                assertThat(r.status().state()).isEqualTo(ConnectionState.CONNECTED);
            } finally {
                r.close();
            }
        }
    }
}

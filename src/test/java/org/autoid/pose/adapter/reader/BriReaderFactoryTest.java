package org.autoid.pose.adapter.reader;

import org.junit.jupiter.api.Test;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

class BriReaderFactoryTest {
    @Test
    void tcpAddressForms() {
        BriReaderConfig c = BriReaderConfig.defaults();
        assertThat(BriReader.tcp("reader1", c).name()).isEqualTo("reader1:2189");
        assertThat(BriReader.tcp("10.0.0.5:3000", c).name()).isEqualTo("10.0.0.5:3000");
        assertThat(BriReader.tcp("[::1]:2190", c).name()).isEqualTo("::1:2190");
        assertThat(BriReader.tcp("::1", c).name()).isEqualTo("::1:2189");
        assertThatThrownBy(() -> BriReader.tcp("host:0", c)).isInstanceOf(IllegalArgumentException.class);
        assertThatThrownBy(() -> BriReader.tcp(":2189", c)).isInstanceOf(IllegalArgumentException.class);
        assertThatThrownBy(() -> BriReader.tcp("host:x", c)).isInstanceOf(IllegalArgumentException.class);
    }

    @Test
    void aMissingSerialPortFailsClearlyAndTheReaderStaysUsable() {
        BriReader r = BriReader.serial("/nonexistent/ttyUSB9", SerialLink.DEFAULT_BAUD, BriReaderConfig.defaults());
        assertThatThrownBy(r::read).isInstanceOf(ReaderException.class).hasMessageContaining("/nonexistent/ttyUSB9");
        assertThat(r.status().state()).isEqualTo(ConnectionState.RECONNECTING);
        r.close();
        r.close();
        assertThat(r.status().state()).isEqualTo(ConnectionState.CLOSED);
        assertThatThrownBy(r::read).isInstanceOf(ReaderException.class).hasMessageContaining("closed");
    }
}

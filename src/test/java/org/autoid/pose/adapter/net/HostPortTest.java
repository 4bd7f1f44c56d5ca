package org.autoid.pose.adapter.net;

import org.junit.jupiter.api.Test;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

/** The one host[:port] parser, used by the BRI reader (2189) and ONS (53). */
class HostPortTest {
    @Test
    void formsOfAnAddress() {
        assertThat(HostPort.parse("reader.local", 2189)).isEqualTo(new HostPort("reader.local", 2189));
        assertThat(HostPort.parse(" 192.168.1.50:5084 ", 2189)).isEqualTo(new HostPort("192.168.1.50", 5084));
        assertThat(HostPort.parse("[::1]:5353", 53)).isEqualTo(new HostPort("::1", 5353));
        assertThat(HostPort.parse("[::1]", 53)).isEqualTo(new HostPort("::1", 53));
        assertThat(HostPort.parse("fe80::1", 53)).isEqualTo(new HostPort("fe80::1", 53));
        assertThat(new HostPort("::1", 53)).hasToString("[::1]:53");
        assertThat(HostPort.parse("127.0.0.1:5353", 53).socketAddress().getPort()).isEqualTo(5353);
    }

    @Test
    void badAddressesSayWhatIsWrong() {
        assertThatThrownBy(() -> HostPort.parse("127.0.0.1:99999", 53)).hasMessageContaining("'127.0.0.1:99999'").hasMessageContaining("1..65535");
        assertThatThrownBy(() -> HostPort.parse("host:x", 53)).hasMessageContaining("port");
        assertThatThrownBy(() -> HostPort.parse(":53", 53)).hasMessageContaining("no host");
        assertThatThrownBy(() -> HostPort.parse("", 53)).hasMessageContaining("no host");
        assertThatThrownBy(() -> HostPort.parse("[::1", 53)).hasMessageContaining("]");
        assertThatThrownBy(() -> HostPort.parse("[::1]53", 53)).hasMessageContaining(":PORT");
    }
}

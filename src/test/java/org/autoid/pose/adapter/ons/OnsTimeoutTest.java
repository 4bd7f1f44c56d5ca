package org.autoid.pose.adapter.ons;

import org.autoid.pose.core.autoid.Epc;
import org.junit.jupiter.api.Test;

import java.net.DatagramSocket;
import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.time.Duration;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

class OnsTimeoutTest {
    @Test
    void aServerThatNeverAnswersTimesOut() throws Exception {
        // A bound UDP socket nobody reads: queries arrive and are never answered.
        try (DatagramSocket silent = new DatagramSocket(new InetSocketAddress(InetAddress.getLoopbackAddress(), 0))) {
            OnsResolver r = OnsResolver.dns(new InetSocketAddress("127.0.0.1", silent.getLocalPort()),
                    Duration.ofMillis(300), "onsepc.com");
            long t0 = System.nanoTime();
            assertThatThrownBy(() -> r.resolve(Epc.parse("urn:epc:id:gid:95100000.12345.1")))
                    .isInstanceOf(OnsTimeoutException.class)
                    .hasMessageContaining("urn:epc:id:gid:95100000.12345.1")
                    .hasMessageContaining("12345.95100000.gid.id.onsepc.com")
                    .hasMessageContaining("within 300 ms");
            assertThat((System.nanoTime() - t0) / 1e6).isBetween(250.0, 3000.0);
        }
    }

    @Test
    void nothingListeningIsAServerError() {
        int port = org.autoid.pose.testing.Tools.freeUdpPort();
        OnsResolver r = OnsResolver.dns(new InetSocketAddress("127.0.0.1", port), Duration.ofMillis(500), "onsepc.com");
        assertThatThrownBy(() -> r.resolve(Epc.parse("urn:epc:id:gid:95100000.12345.1")))
                .isInstanceOf(OnsException.class).hasMessageContaining("12345.95100000.gid.id.onsepc.com")
                .hasMessageContaining("127.0.0.1:" + port);
    }
}

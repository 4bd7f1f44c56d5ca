package org.autoid.pose.autoid;

import com.sun.net.httpserver.HttpServer;
import org.autoid.pose.adapter.ons.OnsResolver;
import org.autoid.pose.adapter.pml.PmlClient;
import org.autoid.pose.core.autoid.Epc;
import org.autoid.pose.core.autoid.ObjectInfo;
import org.autoid.pose.testing.Dnsmasq;
import org.junit.jupiter.api.Test;

import java.io.OutputStream;
import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.net.URI;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.List;

import static org.assertj.core.api.Assertions.assertThat;

/** The whole Auto-ID chain with real parts: EPC hex → ONS (dnsmasq) → PML URL (HTTP on loopback) → ObjectInfo. */
class EpcToDimensionsEndToEndTest {
    @Test
    void briReadToBoxDimensions() throws Exception {
        byte[] pml = Files.readAllBytes(Path.of("samples/box.pml"));
        HttpServer http = HttpServer.create(new InetSocketAddress(InetAddress.getLoopbackAddress(), 0), 0);
        http.createContext("/pml/12345.xml", x -> {
            x.sendResponseHeaders(200, pml.length);
            try (OutputStream o = x.getResponseBody()) {
                o.write(pml);
            }
        });
        http.start();
        String url = "http://127.0.0.1:" + http.getAddress().getPort() + "/pml/12345.xml";
        try (Dnsmasq dns = Dnsmasq.start("onsepc.com", 60, List.of(
                "12345.95100000.gid.id.onsepc.com,10,10,u,EPC+pml,!^.*$!" + url + "!",
                "12345.95100000.gid.id.onsepc.com,20,10,u,EPC+pml,!^.*$!http://127.0.0.1:1/unused.xml!"))) {
            Epc read = Epc.parse("H355AB1C60003039000000001"); // what BRI READ prints for the sample box
            List<URI> urls = OnsResolver.dns(dns.address(), Duration.ofSeconds(2), "onsepc.com").resolve(read);
            assertThat(urls.get(0)).isEqualTo(URI.create(url));
            ObjectInfo box = new PmlClient().load(urls.get(0)).withEpc(read);
            assertThat(box.epc()).contains(read);
            assertThat(box.dimensions().length()).isEqualTo(0.10);
            assertThat(box.dimensions().width()).isEqualTo(0.05);
            assertThat(box.dimensions().height()).isEqualTo(0.05);
            assertThat(box.dimensions().module()).isEqualTo(0.005);
        } finally {
            http.stop(0);
        }
    }
}

package org.autoid.pose.app.cli;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import org.autoid.pose.app.cli.options.ExitCodes;
import org.autoid.pose.testing.Dnsmasq;
import org.junit.jupiter.api.Test;
import picocli.CommandLine;

import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Path;
import java.util.List;

import static org.assertj.core.api.Assertions.assertThat;

class AutoIdCommandsTest {
    record Run(int exit, String out, String err) {}

    static Run run(String... args) {
        CommandLine cl = PoseCommand.commandLine();
        StringWriter out = new StringWriter(), err = new StringWriter();
        cl.setOut(new PrintWriter(out, true));
        cl.setErr(new PrintWriter(err, true));
        int exit = cl.execute(args);
        return new Run(exit, out.toString(), err.toString());
    }

    @Test
    void epcDecodeTextAndJson() throws Exception {
        Run r = run("epc", "decode", "H3074257BF7194E4000001A85");
        assertThat(r.exit()).isZero();
        assertThat(r.out()).contains("sgtin-96", "urn:epc:id:sgtin:0614141.812345.6789",
                "urn:epc:tag:sgtin-96:3.0614141.812345.6789", "3074257BF7194E4000001A85", "812345.0614141.sgtin.id.onsepc.com");
        Run j = run("epc", "decode", "--json", "urn:epc:id:gid:95100000.12345.1");
        JsonNode n = new ObjectMapper().readTree(j.out());
        assertThat(n.get("hex").asText()).isEqualTo("355AB1C60003039000000001");
        assertThat(n.get("scheme").asText()).isEqualTo("gid-96");
        assertThat(n.get("fields").get("objectClass").asText()).isEqualTo("12345");
        assertThat(n.get("tagUri").asText()).isEqualTo("urn:epc:tag:gid-96:95100000.12345.1");
    }

    @Test
    void epcEncode() {
        assertThat(run("epc", "encode", "urn:epc:tag:sgtin-96:3.0614141.812345.6789").out().trim())
                .isEqualTo("3074257BF7194E4000001A85");
        assertThat(run("epc", "encode", "--filter", "3", "--bri", "urn:epc:id:sgtin:0614141.812345.6789").out().trim())
                .isEqualTo("H3074257BF7194E4000001A85");
    }

    @Test
    void badEpcIsOneLineAndExit2() {
        Run r = run("epc", "decode", "99FFFFFFFFFFFFFFFFFFFFFF");
        assertThat(r.exit()).isEqualTo(ExitCodes.USAGE);
        assertThat(r.err().strip().lines()).hasSize(1).first().asString().contains("unknown EPC header 0x99");
        assertThat(run("epc", "encode", "--filter", "9", "urn:epc:id:sgtin:0614141.812345.6789").exit()).isEqualTo(2);
        assertThat(run("epc", "decode").exit()).isEqualTo(2);
    }

    @Test
    void onsResolveWithTablesAndDns() throws Exception {
        Run t = run("ons", "resolve", "urn:epc:id:gid:95100000.12345.1", "--table", "samples/ons-table.txt");
        assertThat(t.exit()).isZero();
        assertThat(Path.of(java.net.URI.create(t.out().strip()))).isEqualTo(Path.of("samples/box.pml").toAbsolutePath());
        assertThat(run("ons", "resolve", "H355AB1C60003039000000001").out().strip()).isEqualTo("classpath:/autoid/box.pml");
        try (Dnsmasq dns = Dnsmasq.start("ons.test", 60, List.of(
                "12345.95100000.gid.id.ons.test,2,0,u,EPC+pml,!^.*$!http://127.0.0.1/b.pml!",
                "12345.95100000.gid.id.ons.test,1,0,u,EPC+pml,!^.*$!http://127.0.0.1/a.pml!",
                "12345.95100000.gid.id.ons.test,1,0,u,EPC+epcis,!^.*$!http://127.0.0.1/epcis!"))) {
            String server = "127.0.0.1:" + dns.port();
            Run d = run("ons", "resolve", "urn:epc:id:gid:95100000.12345.1", "--server", server, "--root", "ons.test");
            assertThat(d.exit()).isZero();
            assertThat(d.out().strip().lines()).containsExactly("http://127.0.0.1/a.pml", "http://127.0.0.1/b.pml");
            assertThat(run("ons", "resolve", "urn:epc:id:gid:95100000.12345.1", "--server", server, "--root", "ons.test",
                    "--service", "EPC+epcis").out().strip()).isEqualTo("http://127.0.0.1/epcis");
            Run nx = run("ons", "resolve", "urn:epc:id:gid:95100000.1.1", "--server", server, "--root", "ons.test");
            assertThat(nx.exit()).isEqualTo(ExitCodes.SOME_FAILED);
            assertThat(nx.err().strip().lines()).hasSize(1).first().asString().contains("1.95100000.gid.id.ons.test", "no such domain");
        }
        assertThat(run("ons", "resolve", "urn:epc:id:gid:1.1.1", "--server", "127.0.0.1:99999").exit()).isEqualTo(2);
        assertThat(run("ons", "resolve", "urn:epc:id:gid:1.1.1", "--server", "127.0.0.1:53", "--table", "x").exit()).isEqualTo(2);
    }

    @Test
    void pmlShow() throws Exception {
        Run r = run("pml", "show", "samples/box.pml");
        assertThat(r.exit()).isZero();
        assertThat(r.out()).contains("length: 0.1 m", "width:  0.05 m", "height: 0.05 m", "module: 0.005 m (from the PML)", "Sample box");
        JsonNode n = new ObjectMapper().readTree(run("pml", "show", "--json", "classpath:/autoid/box.pml").out());
        assertThat(n.get("length_m").asDouble()).isEqualTo(0.10);
        assertThat(n.get("module_m").asDouble()).isEqualTo(0.005);
        assertThat(n.get("module_source").asText()).isEqualTo("pml");
        assertThat(n.get("epc").asText()).isEqualTo("urn:epc:id:gid:95100000.12345.1");
        Run missing = run("pml", "show", "samples/nope.pml");
        assertThat(missing.exit()).isEqualTo(1);
        assertThat(missing.err().strip().lines()).hasSize(1).first().asString().contains("samples/nope.pml", "no such file");
    }
}

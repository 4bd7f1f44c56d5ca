package org.autoid.pose.adapter.ons;

import org.autoid.pose.adapter.pml.PmlClient;
import org.autoid.pose.core.autoid.Epc;
import org.junit.jupiter.api.Test;

import java.net.URI;
import java.nio.file.Path;
import java.util.List;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

class StaticOnsTableTest {
    static final Epc BOX = Epc.parse("H355AB1C60003039000000001");

    @Test
    void samplesTableMapsTheSampleBoxToSamplesBoxPml() {
        List<URI> urls = StaticOnsTable.load(Path.of("samples/ons-table.txt")).resolve(BOX);
        assertThat(urls).containsExactly(Path.of("samples/box.pml").toAbsolutePath().toUri());
        assertThat(new PmlClient().load(urls.get(0)).dimensions().length()).isEqualTo(0.10);
    }

    @Test
    void embeddedTablePointsIntoTheJar() {
        List<URI> urls = StaticOnsTable.embedded().resolve(BOX);
        assertThat(urls).containsExactly(URI.create("classpath:/autoid/box.pml"));
        assertThat(new PmlClient().load(urls.get(0)).dimensions().module()).isEqualTo(0.005);
    }

    @Test
    void keysByClassOrDomainServicesAndOrder() {
        StaticOnsTable t = StaticOnsTable.parse("""
                # comment
                urn:epc:idpat:gid:1.2.*            http://a.test/1.pml
                2.1.gid.id.onsepc.com  EPC+pml     http://a.test/2.pml
                2.1.gid.id.other.test  EPC+pml     http://a.test/other-root.pml
                urn:epc:idpat:gid:1.2.*  EPC+html  page.html
                urn:epc:idpat:sgtin:0614141.000024.*  http://a.test/sgtin.pml
                """, URI.create("http://tables.test/dir/ons.txt"), "onsepc.com");
        assertThat(t.resolve(Epc.parse("urn:epc:id:gid:1.2.3")))
                .containsExactly(URI.create("http://a.test/1.pml"), URI.create("http://a.test/2.pml"));
        assertThat(t.resolve(Epc.parse("urn:epc:id:gid:1.2.3"), "EPC+html")).containsExactly(URI.create("http://tables.test/dir/page.html"));
        assertThat(t.resolve(Epc.parse("urn:epc:id:sgtin:0614141.000024.400"))).containsExactly(URI.create("http://a.test/sgtin.pml"));
        assertThatThrownBy(() -> t.resolve(Epc.parse("urn:epc:id:gid:1.3.3")))
                .isInstanceOf(OnsNoMatchingRecordException.class)
                .hasMessageContaining("urn:epc:id:gid:1.3.3").hasMessageContaining("urn:epc:idpat:gid:1.3.*")
                .hasMessageContaining("3.1.gid.id.onsepc.com").hasMessageContaining("http://tables.test/dir/ons.txt");
    }

    @Test
    void badLinesAreNamed() {
        assertThatThrownBy(() -> StaticOnsTable.parse("justonecolumn\n", URI.create("file:/t.txt"), "onsepc.com"))
                .hasMessageContaining("line 1");
        assertThatThrownBy(() -> StaticOnsTable.parse("\nnot-a-key http://x\n", URI.create("file:/t.txt"), "onsepc.com"))
                .hasMessageContaining("line 2").hasMessageContaining("not-a-key");
    }
}

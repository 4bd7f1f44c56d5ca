package org.autoid.pose.adapter.pml;

import org.autoid.pose.core.autoid.Epc;
import org.autoid.pose.core.autoid.ObjectInfo;
import org.autoid.pose.core.autoid.pml.PmlException;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

class PmlParserTest {
    static final String PAPER = """
            <PML>
              <MSR LABEL="Length" M="1">0.10</MSR>
              <MSR LABEL="Width" M="1">0.05</MSR>
              <MSR LABEL="Height" M="1">0.05</MSR>
            </PML>""";

    static ObjectInfo parse(String xml) {
        return PmlParser.parse(xml.getBytes(StandardCharsets.UTF_8), "test.pml");
    }

    @Test
    void papersFigure11() {
        ObjectInfo o = parse(PAPER);
        assertThat(o.dimensions().length()).isEqualTo(0.10);
        assertThat(o.dimensions().width()).isEqualTo(0.05);
        assertThat(o.dimensions().height()).isEqualTo(0.05);
        assertThat(o.explicitModule()).isEmpty();
        assertThat(o.epc()).isEmpty();
        assertThat(o.name()).isEmpty();
    }

    @Test
    void sampleBoxFileThroughPmlFiles() {
        ObjectInfo o = PmlFiles.load(Path.of("samples/box.pml"));
        assertThat(o.dimensions().length()).isEqualTo(0.10);
        assertThat(o.dimensions().module()).isEqualTo(0.005);
        assertThat(o.explicitModule()).hasValue(0.005);
        assertThat(o.epc()).contains(Epc.parse("H355AB1C60003039000000001"));
        assertThat(o.name()).hasValueSatisfying(n -> assertThat(n).startsWith("Sample box"));
    }

    @Test
    void pmlCoreDocumentGivesTheSameBox() {
        ObjectInfo core = PmlFiles.load(Path.of("samples/box-pmlcore.xml"));
        assertThat(core).isEqualTo(PmlFiles.load(Path.of("samples/box.pml")));
        // the Sensor's own ID (the reader) is not taken for the object's
        assertThat(core.epc().orElseThrow().toPureUri()).isEqualTo("urn:epc:id:gid:95100000.12345.1");
    }

    @Test
    void pmlCoreWithTwoMeasuredTagsIsAmbiguous() {
        String tag = """
                <pmlcore:Tag><pmlcore:Data><pmlcore:XML>
                  <MSR LABEL="Length" M="1">1</MSR><MSR LABEL="Width" M="1">1</MSR><MSR LABEL="Height" M="1">1</MSR>
                </pmlcore:XML></pmlcore:Data></pmlcore:Tag>""";
        String doc = "<pmlcore:Sensor xmlns:pmlcore='urn:autoid:specification:interchange:PMLCore:xml:schema:1'>"
                + "<pmlcore:Observation>" + tag + tag + "</pmlcore:Observation></pmlcore:Sensor>";
        assertThatThrownBy(() -> parse(doc)).isInstanceOf(PmlSyntaxException.class).hasMessageContaining("2 tags");
    }

    @Test
    void pmlCoreWithoutMeasurementsNamesTheMissingOnes() {
        String doc = "<pmlcore:Sensor xmlns:pmlcore='urn:autoid:specification:interchange:PMLCore:xml:schema:1'>"
                + "<pmlcore:Observation><pmlcore:Tag/></pmlcore:Observation></pmlcore:Sensor>";
        assertThatThrownBy(() -> parse(doc)).isInstanceOf(PmlException.class).hasMessageContaining("missing measurement Length");
    }

    @Test
    void wrongUnitsAndMissingHeightNameLabelAndSource() {
        assertThatThrownBy(() -> parse(PAPER.replace("LABEL=\"Width\" M=\"1\"", "LABEL=\"Width\" KG=\"1\"")))
                .isInstanceOf(PmlException.class)
                .hasMessageContaining("test.pml").hasMessageContaining("Width is not a length");
        assertThatThrownBy(() -> parse(PAPER.replace("LABEL=\"Length\" M=\"1\"", "LABEL=\"Length\" M=\"1\" S=\"-2\"")))
                .hasMessageContaining("Length is not a length");
        assertThatThrownBy(() -> parse(PAPER.replace("<MSR LABEL=\"Height\" M=\"1\">0.05</MSR>", "")))
                .hasMessageContaining("test.pml").hasMessageContaining("missing measurement Height");
    }

    @Test
    void malformedXmlAndForeignRoot() {
        assertThatThrownBy(() -> parse("<PML><MSR LABEL=\"Length\" M=\"1\">0.10</PML>"))
                .isInstanceOf(PmlSyntaxException.class).hasMessageContaining("test.pml").hasMessageContaining("malformed XML at line 1");
        assertThatThrownBy(() -> parse("<html><body/></html>"))
                .isInstanceOf(PmlSyntaxException.class).hasMessageContaining("not a PML document");
        assertThatThrownBy(() -> parse("")).isInstanceOf(PmlSyntaxException.class);
    }

    @Test
    void externalEntityCannotDiscloseAFile(@TempDir Path dir) throws Exception {
        Path secret = dir.resolve("secret.txt");
        Files.writeString(secret, "TOP-SECRET-0.42");
        String xxe = "<?xml version=\"1.0\"?>\n<!DOCTYPE PML [<!ENTITY xxe SYSTEM \"" + secret.toUri() + "\">]>\n"
                + "<PML><NAME>&xxe;</NAME>" + PAPER.substring(5);
        assertThatThrownBy(() -> parse(xxe)).isInstanceOf(PmlSyntaxException.class)
                .hasMessageContaining("DOCTYPE/DTD refused")
                .hasMessageNotContaining("TOP-SECRET");
        String parameterEntity = "<?xml version=\"1.0\"?>\n<!DOCTYPE PML [<!ENTITY % p SYSTEM \"" + secret.toUri() + "\"> %p;]>\n" + PAPER;
        assertThatThrownBy(() -> parse(parameterEntity)).isInstanceOf(PmlSyntaxException.class)
                .hasMessageContaining("DOCTYPE/DTD refused");
    }

    @Test
    void billionLaughsIsRefused() {
        StringBuilder dtd = new StringBuilder("<!DOCTYPE PML [<!ENTITY lol0 \"lol\">");
        for (int i = 1; i <= 9; i++) {
            dtd.append("<!ENTITY lol").append(i).append(" \"").append(("&lol" + (i - 1) + ";").repeat(10)).append("\">");
        }
        dtd.append("]>");
        String bomb = "<?xml version=\"1.0\"?>\n" + dtd + "<PML><NAME>&lol9;</NAME>" + PAPER.substring(5);
        long t0 = System.nanoTime();
        assertThatThrownBy(() -> parse(bomb)).isInstanceOf(PmlSyntaxException.class).hasMessageContaining("DOCTYPE/DTD refused");
        assertThat((System.nanoTime() - t0) / 1e9).isLessThan(2.0);
    }
}

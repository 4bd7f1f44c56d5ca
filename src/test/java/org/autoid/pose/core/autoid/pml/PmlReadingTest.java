package org.autoid.pose.core.autoid.pml;

import org.autoid.pose.core.autoid.Epc;
import org.autoid.pose.core.autoid.ObjectInfo;
import org.autoid.pose.core.geometry.BoxDimensions;
import org.junit.jupiter.api.Test;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Optional;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

class PmlReadingTest {
    private static Measurement m(String label, String value) { return new Measurement(label, value, Map.of("M", "1")); }

    private static PmlDocument doc(Measurement... ms) {
        return new PmlDocument(Optional.empty(), Optional.empty(), List.of(ms));
    }

    @Test
    void defaultModuleRuleWithoutModule() {
        ObjectInfo o = PmlReading.toObjectInfo(doc(m("Length", "0.10"), m("Width", "0.05"), m("Height", "0.05")), "t");
        assertThat(o.dimensions().module()).isCloseTo(0.1 / 18, within(1e-12)); // 5.56 mm (marker.md)
        assertThat(o.dimensions()).isEqualTo(BoxDimensions.of(0.10, 0.05, 0.05));
        assertThat(o.explicitModule()).isEmpty();
        assertThat(o.epc()).isEmpty();
    }

    @Test
    void defaultModuleFollowsTheMarkerAxesNotTheFaceEdges() {
        // marker.md: u = min(L/9, W/9, H/5); side 5.s marker runs along the 40 mm Width.
        ObjectInfo o = PmlReading.toObjectInfo(doc(m("Length", "0.08"), m("Width", "0.04"), m("Height", "0.05")), "t");
        assertThat(o.dimensions().module()).isCloseTo(0.04 / 9, within(1e-12)); // 4.44 mm
    }

    @Test
    void explicitModuleWins() {
        ObjectInfo o = PmlReading.toObjectInfo(new PmlDocument(Optional.of("urn:epc:id:gid:95100000.12345.1"), Optional.of("box"),
                List.of(m("Length", "0.10"), m("Width", "0.05"), m("Height", "0.05"), m("Module", "0.005"))), "t");
        assertThat(o.dimensions().module()).isEqualTo(0.005);
        assertThat(o.explicitModule()).hasValue(0.005);
        assertThat(o.epc()).contains(Epc.parse("urn:epc:id:gid:95100000.12345.1"));
        assertThat(o.name()).contains("box");
    }

    @Test
    void eachMissingDimensionIsNamed() {
        for (String missing : PmlReading.REQUIRED) {
            List<Measurement> ms = new ArrayList<>();
            for (String l : PmlReading.REQUIRED) if (!l.equals(missing)) ms.add(m(l, "0.1"));
            assertThatThrownBy(() -> PmlReading.toObjectInfo(doc(ms.toArray(Measurement[]::new)), "src.pml"))
                    .isInstanceOf(PmlException.class).hasMessageContaining("missing measurement " + missing)
                    .hasMessageContaining("src.pml");
        }
    }

    @Test
    void unitsMustBeALength() {
        Measurement kg = new Measurement("Width", "0.05", Map.of("KG", "1"));
        Measurement m2 = new Measurement("Width", "0.05", Map.of("M", "2"));
        Measurement mixed = new Measurement("Height", "0.05", Map.of("M", "1", "S", "-1"));
        Measurement zeroOther = new Measurement("Height", "0.05", Map.of("M", "1", "KG", "0"));
        assertThatThrownBy(() -> PmlReading.toObjectInfo(doc(m("Length", "1"), kg, m("Height", "1")), "f"))
                .hasMessageContaining("Width is not a length").hasMessageContaining("KG=\"1\"");
        assertThatThrownBy(() -> PmlReading.toObjectInfo(doc(m("Length", "1"), m2, m("Height", "1")), "f"))
                .hasMessageContaining("Width is not a length").hasMessageContaining("M=\"2\"");
        assertThatThrownBy(() -> PmlReading.toObjectInfo(doc(m("Length", "1"), m("Width", "1"), mixed), "f"))
                .hasMessageContaining("Height is not a length");
        assertThat(PmlReading.toObjectInfo(doc(m("Length", "1"), m("Width", "1"), zeroOther), "f").dimensions().height())
                .isEqualTo(0.05);
        Measurement none = new Measurement("Length", "1", Map.of());
        assertThatThrownBy(() -> PmlReading.toObjectInfo(doc(none, m("Width", "1"), m("Height", "1")), "f"))
                .hasMessageContaining("Length is not a length").hasMessageContaining("no unit exponents");
    }

    @Test
    void badValues() {
        assertThatThrownBy(() -> PmlReading.toObjectInfo(doc(m("Length", "ten"), m("Width", "1"), m("Height", "1")), "f"))
                .hasMessageContaining("Length is not a number");
        assertThatThrownBy(() -> PmlReading.toObjectInfo(doc(m("Length", "-1"), m("Width", "1"), m("Height", "1")), "f"))
                .hasMessageContaining("Length must be a positive length");
        assertThatThrownBy(() -> PmlReading.toObjectInfo(doc(m("Length", "1"), m("Length", "2"), m("Width", "1"), m("Height", "1")), "f"))
                .hasMessageContaining("Length appears 2 times");
        assertThatThrownBy(() -> PmlReading.toObjectInfo(new PmlDocument(Optional.of("urn:epc:1.2.24.400"), Optional.empty(),
                List.of(m("Length", "1"), m("Width", "1"), m("Height", "1"))), "f"))
                .hasMessageContaining("ID is not a supported EPC");
    }
}

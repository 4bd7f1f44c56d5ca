package org.autoid.pose.core.autoid;

import org.junit.jupiter.api.Test;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

class OnsNameTest {
    @Test
    void examplesFromOns101() {
        assertThat(OnsName.of(Epc.parse("urn:epc:id:sgtin:0614141.000024.400"), OnsName.DEFAULT_ROOT))
                .isEqualTo("000024.0614141.sgtin.id.onsepc.com");
        assertThat(OnsName.of(Epc.parse("urn:epc:id:gid:95100000.12345.1"), "onsepc.com"))
                .isEqualTo("12345.95100000.gid.id.onsepc.com");
    }

    @Test
    void rootIsASettingAndNormalized() {
        Epc e = Epc.parse("urn:epc:id:gid:95100000.12345.1");
        assertThat(OnsName.of(e, "ONS.Example.org.")).isEqualTo("12345.95100000.gid.id.ons.example.org");
        assertThat(OnsName.of(Epc.parse("urn:epc:id:sscc:0614141.1234567890"), "x.test"))
                .isEqualTo("1234567890.0614141.sscc.id.x.test");
        assertThatThrownBy(() -> OnsName.of(e, "")).hasMessageContaining("root");
        assertThatThrownBy(() -> OnsName.of(e, "a..b")).hasMessageContaining("a..b");
    }

    @Test
    void serialDoesNotChangeTheDomain() {
        assertThat(OnsName.of(Epc.parse("urn:epc:id:gid:1.2.3"), "r.test"))
                .isEqualTo(OnsName.of(Epc.parse("urn:epc:id:gid:1.2.4"), "r.test"))
                .isEqualTo("2.1.gid.id.r.test");
    }
}

package org.autoid.pose.core.autoid;

import java.util.List;

/**
 * An EPC without its serial number: the object class that ONS resolves (ONS 1.0.1 §5.2 drops the
 * serial) and the unit a cache or a static ONS table is keyed by. For SSCC there is no separate
 * serial field (the serial reference is the identity), so the class keeps both fields.
 */
public record EpcClass(EpcScheme scheme, List<String> fields) {
    public EpcClass {
        fields = List.copyOf(fields);
    }

    /** TDS pattern URI, e.g. {@code urn:epc:idpat:gid:95100000.12345.*}. */
    public String idpatUri() {
        String joined = String.join(".", fields);
        return "urn:epc:idpat:" + scheme.pureName() + ":" + joined + (scheme == EpcScheme.SSCC_96 ? "" : ".*");
    }

    @Override
    public String toString() { return idpatUri(); }
}

package org.autoid.pose.core.autoid;

import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * SSCC-96 (TDS §14.5.2): header 0x31, filter 3 bits, partition 3 bits, company prefix and serial
 * reference sharing 58 bits, then 24 reserved zero bits. The digit strings keep their leading
 * zeros and together have 17 digits (the serial reference includes the extension digit).
 */
public record Sscc96(int filter, String companyPrefix, String serialReference) implements Epc {
    static final int RESERVED_BITS = 24;

    public Sscc96 {
        EpcFields.checkFilter(filter);
        int partition = EpcPartition.SSCC.partitionForPrefix(companyPrefix);
        EpcFields.checkDigits("SSCC serial reference", serialReference, EpcPartition.SSCC.otherDigits(partition));
    }

    public int partition() { return EpcPartition.SSCC.partitionForPrefix(companyPrefix); }

    @Override public EpcScheme scheme() { return EpcScheme.SSCC_96; }

    @Override
    public String toHex() {
        int p = partition();
        return new Bits96.Writer().put(EpcScheme.SSCC_96.header(), 8).put(filter, 3).put(p, 3)
                .put(Long.parseLong(companyPrefix), EpcPartition.SSCC.prefixBits(p))
                .put(Long.parseLong(serialReference), EpcPartition.SSCC.otherBits(p))
                .put(0, RESERVED_BITS).hex();
    }

    @Override public String toPureUri() { return "urn:epc:id:sscc:" + companyPrefix + "." + serialReference; }

    @Override public String toTagUri() { return "urn:epc:tag:sscc-96:" + filter + "." + companyPrefix + "." + serialReference; }

    /** SSCC has no serial to drop: the class is the whole identity (see {@link EpcClass}). */
    @Override public EpcClass epcClass() { return new EpcClass(scheme(), List.of(companyPrefix, serialReference)); }

    @Override
    public Map<String, String> fields() {
        Map<String, String> m = new LinkedHashMap<>();
        m.put("filter", Integer.toString(filter));
        m.put("partition", Integer.toString(partition()));
        m.put("companyPrefix", companyPrefix);
        m.put("serialReference", serialReference);
        return m;
    }

    @Override public String toString() { return toPureUri(); }
}

package org.autoid.pose.core.autoid;

import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * SGTIN-96 (TDS §14.5.1): header 0x30, filter 3 bits, partition 3 bits, company prefix and item
 * reference sharing 44 bits as the partition says, serial 38 bits. The two digit strings keep
 * their leading zeros and together have 13 digits (the item reference includes the indicator).
 */
public record Sgtin96(int filter, String companyPrefix, String itemReference, long serial) implements Epc {
    static final int SERIAL_BITS = 38;

    public Sgtin96 {
        EpcFields.checkFilter(filter);
        int partition = EpcPartition.SGTIN.partitionForPrefix(companyPrefix);
        EpcFields.checkDigits("SGTIN item reference", itemReference, EpcPartition.SGTIN.otherDigits(partition));
        EpcFields.checkRange("SGTIN-96 serial", serial, SERIAL_BITS);
    }

    /** TDS partition value 0..6 (12-digit prefix … 6-digit prefix). */
    public int partition() { return EpcPartition.SGTIN.partitionForPrefix(companyPrefix); }

    @Override public EpcScheme scheme() { return EpcScheme.SGTIN_96; }

    @Override
    public String toHex() {
        int p = partition();
        return new Bits96.Writer().put(EpcScheme.SGTIN_96.header(), 8).put(filter, 3).put(p, 3)
                .put(Long.parseLong(companyPrefix), EpcPartition.SGTIN.prefixBits(p))
                .put(Long.parseLong(itemReference), EpcPartition.SGTIN.otherBits(p))
                .put(serial, SERIAL_BITS).hex();
    }

    @Override public String toPureUri() { return "urn:epc:id:sgtin:" + companyPrefix + "." + itemReference + "." + serial; }

    @Override
    public String toTagUri() {
        return "urn:epc:tag:sgtin-96:" + filter + "." + companyPrefix + "." + itemReference + "." + serial;
    }

    @Override public EpcClass epcClass() { return new EpcClass(scheme(), List.of(companyPrefix, itemReference)); }

    @Override
    public Map<String, String> fields() {
        Map<String, String> m = new LinkedHashMap<>();
        m.put("filter", Integer.toString(filter));
        m.put("partition", Integer.toString(partition()));
        m.put("companyPrefix", companyPrefix);
        m.put("itemReference", itemReference);
        m.put("serial", Long.toString(serial));
        return m;
    }

    @Override public String toString() { return toPureUri(); }
}

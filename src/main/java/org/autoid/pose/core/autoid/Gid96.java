package org.autoid.pose.core.autoid;

import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/** GID-96 (TDS §14.5.7): header 0x35, General Manager 28 bits, Object Class 24 bits, Serial 36 bits. */
public record Gid96(long generalManager, long objectClass, long serial) implements Epc {
    static final int MANAGER_BITS = 28, CLASS_BITS = 24, SERIAL_BITS = 36;

    public Gid96 {
        EpcFields.checkRange("GID general manager", generalManager, MANAGER_BITS);
        EpcFields.checkRange("GID object class", objectClass, CLASS_BITS);
        EpcFields.checkRange("GID serial", serial, SERIAL_BITS);
    }

    @Override public EpcScheme scheme() { return EpcScheme.GID_96; }

    @Override
    public String toHex() {
        return new Bits96.Writer().put(EpcScheme.GID_96.header(), 8).put(generalManager, MANAGER_BITS)
                .put(objectClass, CLASS_BITS).put(serial, SERIAL_BITS).hex();
    }

    @Override public String toPureUri() { return "urn:epc:id:gid:" + generalManager + "." + objectClass + "." + serial; }

    @Override public String toTagUri() { return "urn:epc:tag:gid-96:" + generalManager + "." + objectClass + "." + serial; }

    @Override
    public EpcClass epcClass() {
        return new EpcClass(scheme(), List.of(Long.toString(generalManager), Long.toString(objectClass)));
    }

    @Override
    public Map<String, String> fields() {
        Map<String, String> m = new LinkedHashMap<>();
        m.put("generalManager", Long.toString(generalManager));
        m.put("objectClass", Long.toString(objectClass));
        m.put("serial", Long.toString(serial));
        return m;
    }

    @Override public String toString() { return toPureUri(); }
}

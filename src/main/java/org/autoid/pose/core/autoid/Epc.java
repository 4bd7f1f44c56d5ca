package org.autoid.pose.core.autoid;

import java.util.Map;

/**
 * An Electronic Product Code in one of the 96-bit encodings of the GS1 Tag Data Standard (TDS):
 * GID-96, SGTIN-96 or SSCC-96. Immutable; converts to the binary (hex), the pure-identity URI and
 * the tag URI. Digits keep their leading zeros (TDS: the partition fixes how many).
 */
public sealed interface Epc permits Gid96, Sgtin96, Sscc96 {

    EpcScheme scheme();

    /** The 96 bits as 24 upper-case hex digits (no {@code H} prefix). */
    String toHex();

    /** {@code urn:epc:id:...}: the identity without the filter value. */
    String toPureUri();

    /** {@code urn:epc:tag:...-96:...}: the identity plus the filter value (TDS §12). */
    String toTagUri();

    /** The EPC without its serial (what ONS resolves). */
    EpcClass epcClass();

    /** The fields by their TDS names, in encoding order, as they appear in the URIs. */
    Map<String, String> fields();

    /**
     * Any accepted text form: 24 hex digits, the BRI reader form {@code H} + 24 hex digits, a
     * pure-identity URI or a tag URI.
     *
     * @throws EpcFormatException naming the problem and the input
     */
    static Epc parse(String text) {
        if (text == null) throw new EpcFormatException("no EPC given", "null");
        String t = text.trim();
        return t.regionMatches(true, 0, "urn:", 0, 4) ? EpcUris.parse(t) : EpcBinary.decode(t);
    }

    /** From hex (optionally {@code H}-prefixed, as BRI {@code READ} prints it). */
    static Epc fromHex(String hex) { return EpcBinary.decode(hex); }

    /** From a pure-identity ({@code urn:epc:id:}) or tag ({@code urn:epc:tag:}) URI. */
    static Epc fromUri(String uri) { return EpcUris.parse(uri); }
}

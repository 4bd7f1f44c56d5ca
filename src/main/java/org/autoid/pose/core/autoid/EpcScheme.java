package org.autoid.pose.core.autoid;

import java.util.Arrays;
import java.util.Optional;

/** The 96-bit EPC binary encodings supported (GS1 Tag Data Standard, TDS), with their 8-bit headers. */
public enum EpcScheme {
    GID_96("gid", "gid-96", 0x35),
    SGTIN_96("sgtin", "sgtin-96", 0x30),
    SSCC_96("sscc", "sscc-96", 0x31);

    private final String pureName;
    private final String tagName;
    private final int header;

    EpcScheme(String pureName, String tagName, int header) {
        this.pureName = pureName;
        this.tagName = tagName;
        this.header = header;
    }

    /** Scheme name in pure-identity URIs ({@code urn:epc:id:<name>:...}) and ONS domains. */
    public String pureName() { return pureName; }

    /** Scheme name in tag URIs ({@code urn:epc:tag:<name>:...}). */
    public String tagName() { return tagName; }

    /** The binary header (TDS table 14-1). */
    public int header() { return header; }

    public static Optional<EpcScheme> byHeader(int header) {
        return Arrays.stream(values()).filter(s -> s.header == header).findFirst();
    }

    public static Optional<EpcScheme> byPureName(String name) {
        return Arrays.stream(values()).filter(s -> s.pureName.equals(name)).findFirst();
    }

    public static Optional<EpcScheme> byTagName(String name) {
        return Arrays.stream(values()).filter(s -> s.tagName.equals(name)).findFirst();
    }
}

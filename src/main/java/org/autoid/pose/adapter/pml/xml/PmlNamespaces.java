package org.autoid.pose.adapter.pml.xml;

/** XML namespaces of PML Core 1.0 (Auto-ID Center, 2003). */
public final class PmlNamespaces {
    public static final String CORE = "urn:autoid:specification:interchange:PMLCore:xml:schema:1";
    public static final String UID = "urn:autoid:specification:universal:Identifier:xml:schema:1";

    private PmlNamespaces() {}
}

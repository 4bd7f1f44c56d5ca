package org.autoid.pose.adapter.pml.xml;

import jakarta.xml.bind.annotation.XmlAccessType;
import jakarta.xml.bind.annotation.XmlAccessorType;
import jakarta.xml.bind.annotation.XmlElement;

/** PML Core 1.0 {@code pmlcore:Tag}: the tagged object's ID ({@code pmluid:ID}) and its data. */
@XmlAccessorType(XmlAccessType.FIELD)
public final class CoreTagXml {
    @XmlElement(name = "ID", namespace = PmlNamespaces.UID)
    public String id;
    @XmlElement(name = "Data", namespace = PmlNamespaces.CORE)
    public CoreDataXml data;
}

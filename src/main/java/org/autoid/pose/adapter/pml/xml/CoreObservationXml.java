package org.autoid.pose.adapter.pml.xml;

import jakarta.xml.bind.annotation.XmlAccessType;
import jakarta.xml.bind.annotation.XmlAccessorType;
import jakarta.xml.bind.annotation.XmlElement;

import java.util.ArrayList;
import java.util.List;

/** PML Core 1.0 {@code pmlcore:Observation}: when, and the tags seen. */
@XmlAccessorType(XmlAccessType.FIELD)
public final class CoreObservationXml {
    @XmlElement(name = "DateTime", namespace = PmlNamespaces.CORE)
    public String dateTime;
    @XmlElement(name = "Tag", namespace = PmlNamespaces.CORE)
    public List<CoreTagXml> tags = new ArrayList<>();
}

package org.autoid.pose.adapter.pml.xml;

import jakarta.xml.bind.annotation.XmlAccessType;
import jakarta.xml.bind.annotation.XmlAccessorType;
import jakarta.xml.bind.annotation.XmlAnyElement;
import jakarta.xml.bind.annotation.XmlElement;
import org.w3c.dom.Element;

import java.util.ArrayList;
import java.util.List;

/** PML Core 1.0 {@code pmlcore:Data}; its {@code pmlcore:XML} holds free XML, kept as DOM. */
@XmlAccessorType(XmlAccessType.FIELD)
public final class CoreDataXml {
    @XmlElement(name = "XML", namespace = PmlNamespaces.CORE)
    public Xml xml;

    @XmlAccessorType(XmlAccessType.FIELD)
    public static final class Xml {
        @XmlAnyElement
        public List<Element> content = new ArrayList<>();
    }
}

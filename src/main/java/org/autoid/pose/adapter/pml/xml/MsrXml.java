package org.autoid.pose.adapter.pml.xml;

import jakarta.xml.bind.annotation.XmlAccessType;
import jakarta.xml.bind.annotation.XmlAccessorType;
import jakarta.xml.bind.annotation.XmlAnyAttribute;
import jakarta.xml.bind.annotation.XmlAttribute;
import jakarta.xml.bind.annotation.XmlValue;

import javax.xml.namespace.QName;
import java.util.HashMap;
import java.util.Map;

/** {@code <MSR LABEL="Length" M="1">0.10</MSR>}: every attribute but LABEL is a unit exponent. */
@XmlAccessorType(XmlAccessType.FIELD)
public final class MsrXml {
    @XmlAttribute(name = "LABEL")
    public String label;
    @XmlAnyAttribute
    public Map<QName, String> exponents = new HashMap<>();
    @XmlValue
    public String value;
}

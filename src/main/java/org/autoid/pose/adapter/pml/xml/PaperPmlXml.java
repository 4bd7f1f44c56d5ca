package org.autoid.pose.adapter.pml.xml;

import jakarta.xml.bind.annotation.XmlAccessType;
import jakarta.xml.bind.annotation.XmlAccessorType;
import jakarta.xml.bind.annotation.XmlElement;
import jakarta.xml.bind.annotation.XmlRootElement;

import java.util.ArrayList;
import java.util.List;

/**
 * The paper's prototype PML (Figure 11): {@code <PML>} with {@code MSR} children, no namespace.
 * This project adds two optional children, {@code <ID>} (the EPC URI) and {@code <NAME>}.
 */
@XmlRootElement(name = "PML")
@XmlAccessorType(XmlAccessType.FIELD)
public final class PaperPmlXml {
    @XmlElement(name = "ID")
    public String id;
    @XmlElement(name = "NAME")
    public String name;
    @XmlElement(name = "MSR")
    public List<MsrXml> measurements = new ArrayList<>();
}

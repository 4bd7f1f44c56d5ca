package org.autoid.pose.adapter.pml.xml;

import jakarta.xml.bind.annotation.XmlAccessType;
import jakarta.xml.bind.annotation.XmlAccessorType;
import jakarta.xml.bind.annotation.XmlElement;
import jakarta.xml.bind.annotation.XmlRootElement;

import java.util.ArrayList;
import java.util.List;

/** PML Core 1.0 {@code pmlcore:Sensor}: the sensor's own ID and its observations. */
@XmlRootElement(name = "Sensor", namespace = PmlNamespaces.CORE)
@XmlAccessorType(XmlAccessType.FIELD)
public final class CoreSensorXml {
    @XmlElement(name = "ID", namespace = PmlNamespaces.UID)
    public String id;
    @XmlElement(name = "Observation", namespace = PmlNamespaces.CORE)
    public List<CoreObservationXml> observations = new ArrayList<>();
}

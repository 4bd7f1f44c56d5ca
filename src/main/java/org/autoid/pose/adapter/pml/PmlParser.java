package org.autoid.pose.adapter.pml;

import jakarta.xml.bind.JAXBContext;
import jakarta.xml.bind.JAXBException;
import jakarta.xml.bind.UnmarshalException;
import org.autoid.pose.adapter.pml.xml.CoreSensorXml;
import org.autoid.pose.adapter.pml.xml.CoreTagXml;
import org.autoid.pose.adapter.pml.xml.MsrXml;
import org.autoid.pose.adapter.pml.xml.PaperPmlXml;
import org.autoid.pose.core.autoid.ObjectInfo;
import org.autoid.pose.core.autoid.pml.Measurement;
import org.autoid.pose.core.autoid.pml.PmlDocument;
import org.autoid.pose.core.autoid.pml.PmlException;
import org.autoid.pose.core.autoid.pml.PmlReading;
import org.w3c.dom.Attr;
import org.w3c.dom.Element;
import org.w3c.dom.NamedNodeMap;
import org.w3c.dom.Node;
import org.xml.sax.SAXParseException;

import javax.xml.XMLConstants;
import java.io.ByteArrayInputStream;
import java.io.InputStream;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;

/**
 * Parses PML with JAXB over a hardened SAX source ({@link SafeXml}). Two forms:
 * <ul>
 * <li>the paper's {@code <PML><MSR LABEL="Length" M="1">0.10</MSR>...</PML>} (+ optional
 *     {@code <ID>}, {@code <NAME>});</li>
 * <li>PML Core 1.0 {@code pmlcore:Sensor/Observation/Tag}: the object is the one {@code Tag}
 *     whose {@code Data/XML} carries {@code MSR} elements (any namespace, at any depth there);
 *     its {@code pmluid:ID} is the EPC, a {@code NAME} element there its name. The Sensor's own
 *     ID is the reader's, not the object's, and is ignored.</li>
 * </ul>
 */
public final class PmlParser {
    private static final JAXBContext CONTEXT = context();

    private PmlParser() {}

    private static JAXBContext context() {
        try {
            return JAXBContext.newInstance(PaperPmlXml.class, CoreSensorXml.class);
        } catch (JAXBException e) {
            throw new IllegalStateException("JAXB context for PML", e);
        }
    }

    public static ObjectInfo parse(byte[] xml, String source) {
        return PmlReading.toObjectInfo(parseDocument(new ByteArrayInputStream(xml), source), source);
    }

    public static ObjectInfo parse(InputStream xml, String source) {
        return PmlReading.toObjectInfo(parseDocument(xml, source), source);
    }

    public static PmlDocument parseDocument(InputStream xml, String source) {
        Object root;
        try {
            root = CONTEXT.createUnmarshaller().unmarshal(SafeXml.source(xml, source));
        } catch (UnmarshalException e) {
            throw syntax(source, e);
        } catch (JAXBException e) {
            throw new PmlSyntaxException(source, "cannot read XML: " + e, e);
        }
        if (root instanceof PaperPmlXml paper) return fromPaper(paper);
        if (root instanceof CoreSensorXml sensor) return fromCore(sensor, source);
        throw new PmlSyntaxException(source, "not a PML document: " + root.getClass().getSimpleName(), null);
    }

    private static PmlException syntax(String source, UnmarshalException e) {
        Throwable cause = e.getLinkedException() != null ? e.getLinkedException() : e.getCause();
        String msg = cause != null && cause.getMessage() != null ? cause.getMessage() : String.valueOf(e.getMessage());
        if (msg.contains("DOCTYPE")) {
            return new PmlSyntaxException(source, "DOCTYPE/DTD refused: PML must not declare a DTD or entities "
                    + "(protection against external entities and entity expansion)", e);
        }
        if (cause instanceof SAXParseException p) {
            return new PmlSyntaxException(source, "malformed XML at line " + p.getLineNumber() + ", column "
                    + p.getColumnNumber() + ": " + p.getMessage(), e);
        }
        if (msg.contains("unexpected element")) {
            return new PmlSyntaxException(source, "not a PML document (root must be <PML> or PML Core <Sensor>): " + msg, e);
        }
        return new PmlSyntaxException(source, "cannot read XML: " + msg, e);
    }

    private static PmlDocument fromPaper(PaperPmlXml pml) {
        List<Measurement> ms = new ArrayList<>();
        for (MsrXml m : pml.measurements) {
            Map<String, String> exps = new HashMap<>();
            m.exponents.forEach((q, v) -> exps.put(q.getLocalPart(), v));
            ms.add(new Measurement(nz(m.label), nz(m.value), exps));
        }
        return new PmlDocument(text(pml.id), text(pml.name), ms);
    }

    private static PmlDocument fromCore(CoreSensorXml sensor, String source) {
        List<CoreTagXml> carriers = new ArrayList<>();
        List<List<Element>> found = new ArrayList<>();
        sensor.observations.forEach(o -> o.tags.forEach(t -> {
            List<Element> msrs = new ArrayList<>();
            if (t.data != null && t.data.xml != null) t.data.xml.content.forEach(e -> collect(e, "MSR", msrs));
            if (!msrs.isEmpty()) {
                carriers.add(t);
                found.add(msrs);
            }
        }));
        if (carriers.size() > 1) {
            throw new PmlSyntaxException(source, "PML Core document has " + carriers.size()
                    + " tags with measurements; expected exactly one object", null);
        }
        if (carriers.isEmpty()) return new PmlDocument(Optional.empty(), Optional.empty(), List.of());
        CoreTagXml tag = carriers.get(0);
        List<Measurement> ms = found.get(0).stream().map(PmlParser::measurement).toList();
        List<Element> names = new ArrayList<>();
        tag.data.xml.content.forEach(e -> collect(e, "NAME", names));
        Optional<String> name = names.isEmpty() ? Optional.empty() : text(names.get(0).getTextContent());
        return new PmlDocument(text(tag.id), name, ms);
    }

    private static void collect(Element e, String localName, List<Element> out) {
        String n = e.getLocalName() != null ? e.getLocalName() : e.getNodeName();
        if (n.equals(localName)) {
            out.add(e);
            return;
        }
        for (Node c = e.getFirstChild(); c != null; c = c.getNextSibling()) {
            if (c instanceof Element child) collect(child, localName, out);
        }
    }

    private static Measurement measurement(Element e) {
        Map<String, String> exps = new HashMap<>();
        NamedNodeMap attrs = e.getAttributes();
        for (int i = 0; i < attrs.getLength(); i++) {
            Attr a = (Attr) attrs.item(i);
            if (XMLConstants.XMLNS_ATTRIBUTE_NS_URI.equals(a.getNamespaceURI())) continue;
            String n = a.getLocalName() != null ? a.getLocalName() : a.getName();
            if (!n.equals("LABEL")) exps.put(n, a.getValue());
        }
        return new Measurement(e.getAttribute("LABEL"), e.getTextContent(), exps);
    }

    private static String nz(String s) { return s == null ? "" : s; }

    private static Optional<String> text(String s) {
        return s == null || s.isBlank() ? Optional.empty() : Optional.of(s.trim());
    }
}

package org.autoid.pose.adapter.pml;

import org.xml.sax.InputSource;
import org.xml.sax.SAXException;
import org.xml.sax.XMLReader;

import javax.xml.XMLConstants;
import javax.xml.parsers.ParserConfigurationException;
import javax.xml.parsers.SAXParserFactory;
import javax.xml.transform.sax.SAXSource;
import java.io.InputStream;

/**
 * A SAX source with DTDs refused outright (OWASP XXE prevention): a {@code DOCTYPE} is a fatal
 * error, so neither external entities (file disclosure) nor entity expansion (billion laughs)
 * can happen. PML never needs a DTD.
 */
final class SafeXml {
    static final String DISALLOW_DOCTYPE = "http://apache.org/xml/features/disallow-doctype-decl";

    private SafeXml() {}

    static SAXSource source(InputStream in, String systemId) {
        try {
            SAXParserFactory f = SAXParserFactory.newInstance();
            f.setNamespaceAware(true);
            f.setXIncludeAware(false);
            f.setValidating(false);
            f.setFeature(XMLConstants.FEATURE_SECURE_PROCESSING, true);
            f.setFeature(DISALLOW_DOCTYPE, true);
            f.setFeature("http://xml.org/sax/features/external-general-entities", false);
            f.setFeature("http://xml.org/sax/features/external-parameter-entities", false);
            f.setFeature("http://apache.org/xml/features/nonvalidating/load-external-dtd", false);
            XMLReader reader = f.newSAXParser().getXMLReader();
            InputSource input = new InputSource(in);
            input.setSystemId(systemId);
            return new SAXSource(reader, input);
        } catch (ParserConfigurationException | SAXException e) {
            throw new IllegalStateException("cannot configure a hardened XML parser", e);
        }
    }
}

package org.autoid.pose.adapter.pml;

import javax.xml.XMLConstants;
import javax.xml.transform.OutputKeys;
import javax.xml.transform.Transformer;
import javax.xml.transform.TransformerException;
import javax.xml.transform.TransformerFactory;
import javax.xml.transform.stream.StreamResult;
import java.io.ByteArrayInputStream;
import java.io.StringWriter;

/**
 * A PML document as text for people (the window's Auto-ID tab): re-indented through the same
 * hardened parser the reader uses ({@link SafeXml}: a DOCTYPE is refused), so what cannot be
 * pretty-printed is exactly what {@link PmlParser} would refuse.
 */
public final class PmlText {
    private PmlText() {}

    /**
     * @return the document re-indented by two spaces
     * @throws PmlSyntaxException naming the source and the parser's reason (not XML, DOCTYPE refused, ...)
     */
    public static String pretty(byte[] xml, String source) {
        try {
            TransformerFactory tf = TransformerFactory.newInstance();
            tf.setAttribute(XMLConstants.ACCESS_EXTERNAL_DTD, "");
            tf.setAttribute(XMLConstants.ACCESS_EXTERNAL_STYLESHEET, "");
            Transformer t = tf.newTransformer();
            t.setOutputProperty(OutputKeys.INDENT, "yes");
            t.setOutputProperty(OutputKeys.OMIT_XML_DECLARATION, "yes");
            t.setOutputProperty("{http://xml.apache.org/xslt}indent-amount", "2");
            StringWriter out = new StringWriter();
            javax.xml.transform.sax.SAXSource in = SafeXml.source(new ByteArrayInputStream(xml), source);
            // The parser's default handler prints "[Fatal Error] ..." to stderr; the reason is in the exception.
            in.getXMLReader().setErrorHandler(new org.xml.sax.helpers.DefaultHandler());
            t.setErrorListener(new javax.xml.transform.ErrorListener() {
                @Override public void warning(TransformerException e) { }
                @Override public void error(TransformerException e) throws TransformerException { throw e; }
                @Override public void fatalError(TransformerException e) throws TransformerException { throw e; }
            });
            t.transform(in, new StreamResult(out));
            // The JDK's serializer keeps the source's own line breaks and adds its own: drop blank lines.
            return out.toString().replaceAll("(?m)^[ \\t]*\\R", "").strip();
        } catch (TransformerException e) {
            Throwable c = e.getException() != null ? e.getException() : e;
            throw new PmlSyntaxException(source, "not well-formed or refused: " + c.getMessage(), e);
        }
    }
}

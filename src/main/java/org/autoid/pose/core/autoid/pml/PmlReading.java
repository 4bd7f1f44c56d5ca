package org.autoid.pose.core.autoid.pml;

import org.autoid.pose.core.autoid.Epc;
import org.autoid.pose.core.autoid.ObjectInfo;

import java.util.List;
import java.util.Map;
import java.util.Optional;

/**
 * Reads a {@link PmlDocument} as an {@link ObjectInfo}: Length, Width, Height (required) and Module
 * (optional, marker.md) must each be a length — exponent {@code M="1"} and no other non-zero
 * exponent (autoid.md: a dimension whose units are not a length is an error, not a number).
 */
public final class PmlReading {
    public static final List<String> REQUIRED = List.of("Length", "Width", "Height");
    public static final String MODULE = "Module";

    private PmlReading() {}

    /** @param source the file or URL, named in every error */
    public static ObjectInfo toObjectInfo(PmlDocument doc, String source) {
        double l = length(doc, REQUIRED.get(0), source).orElseThrow(() -> missing(source, "Length"));
        double w = length(doc, REQUIRED.get(1), source).orElseThrow(() -> missing(source, "Width"));
        double h = length(doc, REQUIRED.get(2), source).orElseThrow(() -> missing(source, "Height"));
        Double module = length(doc, MODULE, source).orElse(null);
        Epc epc = doc.id().map(id -> {
            try {
                return Epc.parse(id);
            } catch (IllegalArgumentException e) {
                throw new PmlException(source, "ID is not a supported EPC: " + e.getMessage());
            }
        }).orElse(null);
        return ObjectInfo.of(epc, l, w, h, module, doc.name().orElse(null));
    }

    private static PmlException missing(String source, String label) {
        return new PmlException(source, "missing measurement " + label + " (MSR LABEL=\"" + label + "\")");
    }

    private static Optional<Double> length(PmlDocument doc, String label, String source) {
        List<Measurement> found = doc.measurements().stream().filter(m -> m.label().equalsIgnoreCase(label)).toList();
        if (found.isEmpty()) return Optional.empty();
        if (found.size() > 1) throw new PmlException(source, "measurement " + label + " appears " + found.size() + " times");
        Measurement m = found.get(0);
        checkIsLength(m, label, source);
        double v;
        try {
            v = Double.parseDouble(m.value().trim());
        } catch (NumberFormatException e) {
            throw new PmlException(source, "measurement " + label + " is not a number: '" + m.value().trim() + "'");
        }
        if (!(v > 0) || Double.isInfinite(v)) throw new PmlException(source, "measurement " + label + " must be a positive length in metres, is " + v);
        return Optional.of(v);
    }

    private static void checkIsLength(Measurement m, String label, String source) {
        boolean metreOne = false;
        for (Map.Entry<String, String> e : m.exponents().entrySet()) {
            double exp;
            try {
                exp = Double.parseDouble(e.getValue().trim());
            } catch (NumberFormatException ex) {
                throw new PmlException(source, "measurement " + label + " has a non-numeric unit exponent "
                        + e.getKey() + "=\"" + e.getValue() + "\"");
            }
            if (e.getKey().equalsIgnoreCase("M")) metreOne = exp == 1;
            if (!e.getKey().equalsIgnoreCase("M") && exp != 0) {
                throw new PmlException(source, "measurement " + label + " is not a length: units " + m.unitText() + " (expected M=\"1\" only)");
            }
        }
        if (!metreOne) {
            throw new PmlException(source, "measurement " + label + " is not a length: units " + m.unitText() + " (expected M=\"1\")");
        }
    }
}

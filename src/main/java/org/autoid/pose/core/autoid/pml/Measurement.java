package org.autoid.pose.core.autoid.pml;

import java.util.Map;
import java.util.Objects;
import java.util.TreeMap;

/**
 * A PML {@code MSR}: a labelled value and its SI base-unit exponents, i.e. every attribute other
 * than {@code LABEL} ({@code M="1"} is metres to the first power). Values are kept as text so
 * that a bad number is reported by the reader with its label and source.
 */
public record Measurement(String label, String value, Map<String, String> exponents) {
    public Measurement {
        Objects.requireNonNull(label, "label");
        Objects.requireNonNull(value, "value");
        exponents = Map.copyOf(exponents);
    }

    /** The exponents in a stable order, for messages: {@code M="1" KG="1"}. */
    public String unitText() {
        StringBuilder b = new StringBuilder();
        new TreeMap<>(exponents).forEach((k, v) -> b.append(b.length() == 0 ? "" : " ").append(k).append("=\"").append(v).append('"'));
        return b.length() == 0 ? "no unit exponents" : b.toString();
    }
}

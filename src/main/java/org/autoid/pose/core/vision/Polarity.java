package org.autoid.pose.core.vision;

/** Which way round the marker is printed (marker.md, "Polarity"). */
public enum Polarity {
    /** Light marker on a dark face: the paper's monochrome box with a white pattern. */
    LIGHT,
    /** Dark marker printed on a light label. */
    DARK,
    /** Try light first, then dark. */
    AUTO;

    public static Polarity parse(String s) {
        for (Polarity p : values()) if (p.name().equalsIgnoreCase(s)) return p;
        throw new IllegalArgumentException("polarity must be auto, light or dark (was '" + s + "')");
    }
}

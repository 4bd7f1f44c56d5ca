package org.autoid.pose.adapter.reader.sim;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Optional;
import java.util.Set;

/**
 * One connection's reader attributes ({@code ATTRIB}), with BRI's defaults and value checks.
 * Unknown names and bad values make {@code ATTRIB} answer {@code ERR}, as on a real reader.
 */
final class SimAttributes {
    private static final Map<String, String> DEFAULTS = new LinkedHashMap<>();

    static {
        DEFAULTS.put("ANTS", "1");
        DEFAULTS.put("ANTTRIES", "3");
        DEFAULTS.put("BAUD", "115200");
        DEFAULTS.put("FIELDSEP", " ");
        DEFAULTS.put("IDTRIES", "1");
        DEFAULTS.put("NOTAGRPT", "OFF");
        DEFAULTS.put("RDTRIES", "3");
        DEFAULTS.put("RPTTIMEOUT", "0");
        DEFAULTS.put("TAGTYPE", "EPCC1G2");
        DEFAULTS.put("TTY", "ON");
        DEFAULTS.put("WRTRIES", "3");
    }

    private static final Set<String> TAG_TYPES = Set.of("EPCC1G2", "ISO6B", "G2", "EPCC1");
    private static final Set<String> BAUDS = Set.of("9600", "19200", "38400", "57600", "115200");

    private final Map<String, String> values = new LinkedHashMap<>(DEFAULTS);

    void reset() {
        values.clear();
        values.putAll(DEFAULTS);
    }

    Optional<String> get(String name) {
        return Optional.ofNullable(values.get(name.toUpperCase(Locale.ROOT)));
    }

    Map<String, String> all() {
        return Map.copyOf(values);
    }

    /** Validates a value; returns it normalised, or empty when the reader would say ERR. */
    static Optional<String> check(String name, String value) {
        String v = value.strip().toUpperCase(Locale.ROOT);
        switch (name) {
            case "ANTS" -> {
                List<String> parts = new ArrayList<>();
                for (String p : v.split(",", -1)) {
                    String s = p.strip();
                    if (!s.matches("[1-4]") || parts.contains(s)) return Optional.empty();
                    parts.add(s);
                }
                return Optional.of(String.join(",", parts));
            }
            case "ANTTRIES", "IDTRIES", "RDTRIES", "WRTRIES" -> {
                return v.matches("\\d{1,3}") && Integer.parseInt(v) >= 1 && Integer.parseInt(v) <= 255
                        ? Optional.of(String.valueOf(Integer.parseInt(v))) : Optional.empty();
            }
            case "RPTTIMEOUT" -> {
                return v.matches("\\d{1,6}") ? Optional.of(v) : Optional.empty();
            }
            case "BAUD" -> {
                return BAUDS.contains(v) ? Optional.of(v) : Optional.empty();
            }
            case "NOTAGRPT", "TTY" -> {
                return v.equals("ON") || v.equals("OFF") ? Optional.of(v) : Optional.empty();
            }
            case "TAGTYPE" -> {
                return TAG_TYPES.contains(v) ? Optional.of(v) : Optional.empty();
            }
            case "FIELDSEP" -> {
                return value.length() == 1 ? Optional.of(value) : Optional.empty();
            }
            default -> {
                return Optional.empty();
            }
        }
    }

    static boolean known(String name) {
        return DEFAULTS.containsKey(name);
    }

    void set(String name, String normalised) {
        values.put(name, normalised);
    }

    List<Integer> antennas() {
        List<Integer> a = new ArrayList<>();
        for (String s : values.get("ANTS").split(",")) a.add(Integer.parseInt(s));
        return a;
    }

    boolean on(String name) {
        return "ON".equals(values.get(name));
    }
}

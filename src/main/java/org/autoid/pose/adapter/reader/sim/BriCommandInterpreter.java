package org.autoid.pose.adapter.reader.sim;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Optional;

/**
 * The simulated reader's command language for one connection: pure logic (no I/O, no clock of
 * its own), so it can be fuzzed. {@link #execute} answers one command line with the reply
 * lines, always ending in {@code OK>}; {@link #tick} produces asynchronous {@code EVT:TAG}
 * lines while a {@code READ ... REPORT=EVENT} is running.
 *
 * <p>Supported, after the BRI manual: {@code READ} ({@code R}, {@code RD}) with fields
 * {@code TAGID}/{@code EPCID}, {@code ANT}/{@code ANTENNA}, {@code COUNT}, {@code TIME},
 * {@code "literals"}, {@code WHERE EPCID=H...}, {@code REPORT=EVENT|EVENTALL|NO},
 * {@code STOP}, {@code POLL}; {@code ATTRIB} (set, read back, list); {@code VER}/{@code VERSION};
 * {@code PING}; {@code RESET}. Anything else, and any command over 255 characters, is {@code ERR}.
 */
public final class BriCommandInterpreter {
    public static final List<String> DEFAULT_VERSION = List.of(
            "IM5 RFID Reader Ver 9.11",
            "Basic Reader Interface Version 3.01",
            "FCC 915MHz",
            "pose station BRI simulator");

    private enum Mode { SINGLE, EVENT, EVENTALL, NO }

    private enum Kind { LITERAL, ANT, EPC, COUNT, TIME }

    private record Field(Kind kind, String literal) {}

    private record Token(String text, boolean quoted) {}

    /** EVENTALL re-reports a tag at most this often. */
    static final long EVENTALL_REPEAT_MS = 200;
    private static final int TAG_LIST_MAX = 1000;

    private final TagField field;
    private final List<String> version;
    private final SimAttributes attributes = new SimAttributes();

    private Mode mode = Mode.SINGLE;
    private List<Field> continuousFields = List.of(new Field(Kind.EPC, null));
    private String continuousWhere;
    private final Map<String, SimTag> tagList = new LinkedHashMap<>();
    private final Map<String, Long> lastReported = new LinkedHashMap<>();

    public BriCommandInterpreter(TagField field) {
        this(field, DEFAULT_VERSION);
    }

    public BriCommandInterpreter(TagField field, List<String> version) {
        this.field = field;
        this.version = List.copyOf(version);
    }

    /** Whether CR also ends a command (the TTY attribute). */
    public boolean tty() {
        return attributes.on("TTY");
    }

    /** Answers one command line (without its line end). */
    public List<String> execute(String commandLine, long nowMs) {
        List<String> out = new ArrayList<>();
        try {
            run(commandLine, nowMs, out);
        } catch (BadCommand e) {
            out.clear();
            out.add("ERR");
        }
        out.add("OK>");
        return out;
    }

    /** Asynchronous report lines due at {@code nowMs}. */
    public List<String> tick(long nowMs) {
        if (mode == Mode.SINGLE) return List.of();
        List<String> out = new ArrayList<>();
        for (SimTag t : visible(nowMs, continuousWhere)) {
            boolean isNew = !tagList.containsKey(t.epcHex());
            if (isNew) {
                if (tagList.size() >= TAG_LIST_MAX) tagList.remove(tagList.keySet().iterator().next());
                tagList.put(t.epcHex(), t);
            }
            boolean due = mode == Mode.EVENTALL
                    && nowMs - lastReported.getOrDefault(t.epcHex(), Long.MIN_VALUE / 2) >= EVENTALL_REPEAT_MS;
            if ((isNew && mode == Mode.EVENT) || due) {
                lastReported.put(t.epcHex(), nowMs);
                out.add("EVT:TAG " + format(t, continuousFields, nowMs));
            }
        }
        return out;
    }

    private static final class BadCommand extends Exception {
        BadCommand() {
            super(null, null, false, false);
        }
    }

    private void run(String line, long nowMs, List<String> out) throws BadCommand {
        if (line.equals(BriCommandFramer.OVERFLOW) || line.equals(BriCommandFramer.BAD_BYTES)) throw new BadCommand();
        if (line.length() > BriCommandFramer.MAX_COMMAND) throw new BadCommand();
        String trimmed = line.strip();
        if (trimmed.isEmpty()) return; // an empty command just gets its OK>
        int sp = indexOfSeparator(trimmed);
        String keyword = (sp < 0 ? trimmed : trimmed.substring(0, sp)).toUpperCase(Locale.ROOT);
        String rest = sp < 0 ? "" : trimmed.substring(sp + 1).strip();
        switch (keyword) {
            case "READ", "RD", "R" -> read(rest, nowMs, out);
            case "ATTRIB", "ATTR", "A" -> attrib(rest, out);
            case "VER", "VERSION" -> {
                if (!rest.isEmpty()) throw new BadCommand();
                out.addAll(version);
            }
            case "PING" -> {
                if (!rest.isEmpty()) throw new BadCommand();
            }
            case "RESET" -> {
                if (!rest.isEmpty()) throw new BadCommand();
                attributes.reset();
                mode = Mode.SINGLE;
                tagList.clear();
                lastReported.clear();
            }
            default -> throw new BadCommand();
        }
    }

    private static int indexOfSeparator(String s) {
        for (int i = 0; i < s.length(); i++) {
            char c = s.charAt(i);
            if (c == ' ' || c == '\t' || c == '"' || c == ',') return i;
        }
        return -1;
    }

    private void read(String rest, long nowMs, List<String> out) throws BadCommand {
        List<Field> fields = new ArrayList<>();
        String where = null;
        Mode report = null;
        boolean stop = false, poll = false;
        List<Token> tokens = tokenize(rest);
        for (int i = 0; i < tokens.size(); i++) {
            Token t = tokens.get(i);
            if (t.quoted()) {
                fields.add(new Field(Kind.LITERAL, t.text()));
                continue;
            }
            String u = t.text().toUpperCase(Locale.ROOT);
            if (u.equals("WHERE")) {
                if (i + 1 >= tokens.size()) throw new BadCommand();
                where = whereEpc(tokens.get(++i).text());
            } else if (u.startsWith("REPORT=")) {
                report = switch (u.substring(7)) {
                    case "EVENT" -> Mode.EVENT;
                    case "EVENTALL" -> Mode.EVENTALL;
                    case "NO" -> Mode.NO;
                    default -> throw new BadCommand();
                };
            } else if (u.startsWith("TAGTYPE=")) {
                if (SimAttributes.check("TAGTYPE", u.substring(8)).isEmpty()) throw new BadCommand();
            } else if (u.equals("STOP")) {
                stop = true;
            } else if (u.equals("POLL")) {
                poll = true;
            } else {
                fields.add(new Field(switch (u) {
                    case "ANT", "ANTENNA" -> Kind.ANT;
                    case "TAGID", "EPCID", "EPC" -> Kind.EPC;
                    case "COUNT" -> Kind.COUNT;
                    case "TIME", "TIMESTAMP" -> Kind.TIME;
                    default -> throw new BadCommand();
                }, null));
            }
        }
        if ((stop ? 1 : 0) + (poll ? 1 : 0) + (report != null ? 1 : 0) > 1) throw new BadCommand();
        if (fields.stream().noneMatch(f -> f.kind() != Kind.LITERAL)) fields.add(new Field(Kind.EPC, null));
        if (stop) {
            mode = Mode.SINGLE;
            return;
        }
        if (poll) {
            for (SimTag t : tagList.values()) out.add(format(t, continuousFields, nowMs));
            tagList.clear();
            if (out.isEmpty() && attributes.on("NOTAGRPT")) out.add("NOTAG");
            return;
        }
        if (report != null) {
            // A new continuous read ends the previous one and starts collecting afresh.
            mode = report;
            continuousFields = List.copyOf(fields);
            continuousWhere = where;
            tagList.clear();
            lastReported.clear();
            return;
        }
        for (SimTag t : visible(nowMs, where)) out.add(format(t, fields, nowMs));
        if (out.isEmpty() && attributes.on("NOTAGRPT")) out.add("NOTAG");
    }

    private static String whereEpc(String condition) throws BadCommand {
        String u = condition.toUpperCase(Locale.ROOT);
        String value;
        if (u.startsWith("EPCID=")) value = u.substring(6);
        else if (u.startsWith("TAGID=")) value = u.substring(6);
        else throw new BadCommand();
        if (!value.startsWith("H") || !org.autoid.pose.adapter.reader.TagRead.isValidHex(value)) throw new BadCommand();
        return org.autoid.pose.adapter.reader.TagRead.normalize(value);
    }

    private List<SimTag> visible(long nowMs, String where) {
        String type = attributes.get("TAGTYPE").orElse("EPCC1G2");
        if (!type.equals("EPCC1G2") && !type.equals("G2")) return List.of(); // simulated tags are all Gen2
        List<SimTag> tags = field.visible(nowMs, attributes.antennas());
        if (where == null) return tags;
        return tags.stream().filter(t -> t.epcHex().equals(where)).toList();
    }

    private String format(SimTag t, List<Field> fields, long nowMs) {
        String sep = attributes.get("FIELDSEP").orElse(" ");
        StringBuilder sb = new StringBuilder();
        boolean afterLiteral = false;
        for (Field f : fields) {
            if (f.kind() == Kind.LITERAL) {
                sb.append(f.literal());
                afterLiteral = true;
                continue;
            }
            if (sb.length() > 0 && !afterLiteral) sb.append(sep);
            afterLiteral = false;
            switch (f.kind()) {
                case ANT -> sb.append(t.antenna());
                case EPC -> sb.append('H').append(t.epcHex());
                case COUNT -> sb.append(1);
                case TIME -> sb.append(nowMs);
                default -> { }
            }
        }
        return sb.toString();
    }

    private void attrib(String rest, List<String> out) throws BadCommand {
        if (rest.isEmpty()) {
            for (Map.Entry<String, String> e : new java.util.TreeMap<>(attributes.all()).entrySet()) {
                out.add(e.getKey() + "=" + e.getValue());
            }
            return;
        }
        if (!rest.contains("=")) {
            for (String name : rest.split("[\\s,]+")) {
                String n = name.toUpperCase(Locale.ROOT);
                Optional<String> v = attributes.get(n);
                if (v.isEmpty()) throw new BadCommand();
                out.add(n + "=" + v.get());
            }
            return;
        }
        // NAME=VALUE[,NAME=VALUE]; a comma piece without '=' continues the previous value (ANTS=1,2).
        List<String[]> assignments = new ArrayList<>();
        for (String word : rest.split("\\s+")) {
            for (String piece : word.split(",", -1)) {
                int eq = piece.indexOf('=');
                if (eq < 0) {
                    if (assignments.isEmpty()) throw new BadCommand();
                    String[] last = assignments.get(assignments.size() - 1);
                    last[1] = last[1] + "," + piece;
                } else {
                    assignments.add(new String[]{piece.substring(0, eq).toUpperCase(Locale.ROOT), piece.substring(eq + 1)});
                }
            }
        }
        List<String[]> checked = new ArrayList<>();
        for (String[] a : assignments) {
            if (!SimAttributes.known(a[0])) throw new BadCommand();
            Optional<String> v = SimAttributes.check(a[0], a[1]);
            if (v.isEmpty()) throw new BadCommand();
            checked.add(new String[]{a[0], v.get()});
        }
        for (String[] a : checked) attributes.set(a[0], a[1]);
    }

    private static List<Token> tokenize(String s) throws BadCommand {
        List<Token> tokens = new ArrayList<>();
        int i = 0;
        while (i < s.length()) {
            char c = s.charAt(i);
            if (c == ' ' || c == '\t' || c == ',') {
                i++;
            } else if (c == '"') {
                int end = s.indexOf('"', i + 1);
                if (end < 0) throw new BadCommand();
                tokens.add(new Token(s.substring(i + 1, end), true));
                i = end + 1;
            } else {
                int j = i;
                while (j < s.length() && " \t,\"".indexOf(s.charAt(j)) < 0) j++;
                tokens.add(new Token(s.substring(i, j), false));
                i = j;
            }
        }
        return tokens;
    }
}

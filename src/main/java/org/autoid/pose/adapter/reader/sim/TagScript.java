package org.autoid.pose.adapter.reader.sim;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

/**
 * The simulator's tags file: one tag per line, {@code EPC-hex [antenna] [from_ms] [to_ms]},
 * whitespace-separated; antenna defaults to 1, from to 0, to to forever (times are
 * milliseconds since the simulator started). {@code #} starts a comment; blank lines are ignored.
 * <pre>
 * # a box on antenna 1 from 0.5 s to 3 s, another always there on antenna 2
 * 3005FB63AC1F3681EC880468 1 500 3000
 * 35000000A0000000000004D2 2
 * </pre>
 */
public final class TagScript {
    private TagScript() {}

    public static List<SimTag> load(Path file) throws IOException {
        return parse(Files.readAllLines(file, StandardCharsets.UTF_8), file.toString());
    }

    public static List<SimTag> parse(List<String> lines, String source) {
        List<SimTag> tags = new ArrayList<>();
        for (int i = 0; i < lines.size(); i++) {
            String line = lines.get(i);
            int hash = line.indexOf('#');
            if (hash >= 0) line = line.substring(0, hash);
            line = line.strip();
            if (line.isEmpty()) continue;
            String[] f = line.split("\\s+");
            try {
                if (f.length > 4) throw new IllegalArgumentException("too many fields");
                int antenna = f.length > 1 ? Integer.parseInt(f[1]) : 1;
                long from = f.length > 2 ? Long.parseLong(f[2]) : 0;
                long to = f.length > 3 ? Long.parseLong(f[3]) : SimTag.FOREVER;
                tags.add(new SimTag(f[0], antenna, from, to));
            } catch (IllegalArgumentException e) {
                throw new IllegalArgumentException(source + ":" + (i + 1) + ": expected 'EPC-hex [antenna] [from_ms] [to_ms]': "
                        + e.getMessage(), e);
            }
        }
        return tags;
    }
}

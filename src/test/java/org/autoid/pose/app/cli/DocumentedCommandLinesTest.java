package org.autoid.pose.app.cli;

import org.junit.jupiter.api.Test;
import picocli.CommandLine;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import java.util.stream.Stream;

import static org.assertj.core.api.Assertions.assertThat;

/**
 * Every command line the README and docs/*.md show (code blocks, and inline code, starting with
 * {@code java -jar target/pose.jar} or {@code pose }) goes through picocli's parser (parsed, not
 * run): an unknown option or subcommand, or two options that exclude each other, fails the test.
 */
class DocumentedCommandLinesTest {
    private static final String JAR = "java -jar target/pose.jar";
    private static final Pattern INLINE = Pattern.compile("`(" + Pattern.quote(JAR) + "[^`]*)`");

    record DocLine(String where, String command) {}

    @Test
    void everyDocumentedCommandLineParses() throws IOException {
        List<DocLine> lines = documentedLines();
        assertThat(lines).as("command lines found in README.md and docs/*.md").hasSizeGreaterThan(30);
        assertThat(lines).anyMatch(l -> l.command().contains("--station")).anyMatch(l -> l.command().contains(" reader "))
                .anyMatch(l -> l.command().contains("ons resolve"));
        List<String> failures = new ArrayList<>();
        for (DocLine l : lines) {
            String[] args = PoseCommand.rewriteModeFlags(arguments(l.command()).toArray(String[]::new));
            try {
                PoseCommand.commandLine().parseArgs(args);
            } catch (CommandLine.UnmatchedArgumentException | CommandLine.MutuallyExclusiveArgsException e) {
                failures.add(l.where() + ": " + l.command() + "\n    " + e.getMessage());
            } catch (CommandLine.ParameterException e) {
                // a placeholder value (PATH..., camera.json that is not there) is not what this test is about
            }
        }
        assertThat(failures).as("documented command lines that picocli refuses").isEmpty();
    }

    @Test
    void theWalkerSeesAnUnknownOptionAsOne() {
        String[] args = PoseCommand.rewriteModeFlags(arguments(JAR + " --station --sim --no-such-flag 3 # comment").toArray(String[]::new));
        org.assertj.core.api.Assertions.assertThatThrownBy(() -> PoseCommand.commandLine().parseArgs(args))
                .isInstanceOf(CommandLine.UnmatchedArgumentException.class).hasMessageContaining("--no-such-flag");
        assertThat(arguments("pose reader --tcp 'a b' --count 2 > out.txt &")).containsExactly("reader", "--tcp", "a b", "--count", "2");
    }

    static List<DocLine> documentedLines() throws IOException {
        Path root = Path.of("").toAbsolutePath();
        List<Path> docs = new ArrayList<>();
        docs.add(root.resolve("README.md"));
        try (Stream<Path> s = Files.list(root.resolve("docs"))) {
            s.filter(p -> p.toString().endsWith(".md")).sorted().forEach(docs::add);
        }
        List<DocLine> out = new ArrayList<>();
        for (Path doc : docs) {
            List<String> text = Files.readAllLines(doc, StandardCharsets.UTF_8);
            boolean inBlock = false;
            for (int i = 0; i < text.size(); i++) {
                String line = text.get(i);
                String where = root.relativize(doc) + ":" + (i + 1);
                if (line.strip().startsWith("```")) {
                    inBlock = !inBlock;
                    continue;
                }
                if (inBlock) {
                    StringBuilder joined = new StringBuilder(line);
                    while (joined.toString().stripTrailing().endsWith("\\") && i + 1 < text.size()) {
                        String s = joined.toString().stripTrailing();
                        joined.setLength(0);
                        joined.append(s, 0, s.length() - 1).append(' ').append(text.get(++i).strip());
                    }
                    for (String segment : joined.toString().split("&&|;|\\|")) addIfCommand(out, where, segment.strip());
                } else {
                    Matcher m = INLINE.matcher(line);
                    while (m.find()) addIfCommand(out, where, m.group(1).strip());
                }
            }
        }
        return out;
    }

    private static void addIfCommand(List<DocLine> out, String where, String segment) {
        if (segment.startsWith("$ ")) segment = segment.substring(2);
        if (segment.equals(JAR) || segment.startsWith(JAR + " ")) {
            out.add(new DocLine(where, segment));
        } else if (segment.startsWith("pose ")) {
            List<String> a = arguments(segment);
            // "pose station: tag arrived ..." is output shown in a block, not a command
            if (a.isEmpty() || !a.get(0).endsWith(":")) out.add(new DocLine(where, segment));
        }
    }

    /** The program's arguments: shell words after the program, up to a comment, a redirection or a trailing &. */
    static List<String> arguments(String command) {
        String rest = command.startsWith(JAR) ? command.substring(JAR.length()) : command.substring("pose".length());
        List<String> words = new ArrayList<>();
        StringBuilder w = new StringBuilder();
        boolean inWord = false;
        char quote = 0;
        for (int i = 0; i < rest.length(); i++) {
            char c = rest.charAt(i);
            if (quote != 0) {
                if (c == quote) quote = 0;
                else w.append(c);
            } else if (c == '\'' || c == '"') {
                quote = c;
                inWord = true;
            } else if (Character.isWhitespace(c)) {
                if (inWord) words.add(w.toString());
                w.setLength(0);
                inWord = false;
            } else if (!inWord && (c == '#' || c == '>' || c == '&' || c == '<')) {
                break;
            } else if (!inWord && c == '2' && i + 1 < rest.length() && rest.charAt(i + 1) == '>') {
                break;
            } else {
                w.append(c);
                inWord = true;
            }
        }
        if (inWord) words.add(w.toString());
        return words;
    }
}

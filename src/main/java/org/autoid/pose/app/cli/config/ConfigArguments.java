package org.autoid.pose.app.cli.config;

import org.autoid.pose.adapter.files.PrivateFiles;
import picocli.CommandLine;
import picocli.CommandLine.Model.ArgGroupSpec;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Model.OptionSpec;

import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.HashSet;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Set;
import java.util.regex.Pattern;

/**
 * {@code pose SUBCOMMAND --config FILE [options]} for every subcommand (issue 19): the file's
 * entries become the options they name, placed before the command line's, and an option the
 * command line names itself (under any of its aliases) is taken from the command line only —
 * also for the other members of its exclusive group, so {@code --frames DIR} on the command line
 * replaces {@code sim = true} in the file. This works on picocli's model of the command, so it
 * needs no list of options and follows mixins and groups added later.
 *
 * <p>A file with a key naming a secret (password, token, username) must not be readable by others,
 * nor may a file named by a {@code *-credentials} or {@code *-password-file} option, wherever it
 * was given.
 */
public final class ConfigArguments {
    public static final String OPTION = "--config";
    /** Keys whose values are MQTT (or other) credentials themselves. */
    private static final Pattern SECRET_KEY = Pattern.compile(".*(password|passwd|secret|token|username).*");
    /** Options whose value is the path of a file holding credentials. */
    private static final Pattern SECRET_FILE_OPTION = Pattern.compile("--.*(credentials|password-file|secret-file)");

    private ConfigArguments() {}

    /** {@code args} with {@code --config FILE} replaced by the file's options; {@code args} itself when there is none. */
    public static String[] expand(CommandLine root, String[] args) throws ConfigException {
        CommandLine cmd = root;
        int start = 0;
        while (start < args.length && cmd.getSubcommands().containsKey(args[start])) cmd = cmd.getSubcommands().get(args[start++]);
        List<String> given = new ArrayList<>(Arrays.asList(args).subList(start, args.length));
        Path config = null;
        for (int i = 0; i < given.size() && !given.get(i).equals("--"); i++) {
            String a = given.get(i);
            String value;
            if (a.equals(OPTION)) {
                if (i + 1 >= given.size()) throw new ConfigException(OPTION + " needs a FILE");
                value = given.remove(i + 1);
            } else if (a.startsWith(OPTION + "=")) value = a.substring(OPTION.length() + 1);
            else continue;
            given.remove(i--);
            if (config != null) throw new ConfigException(OPTION + " given twice (" + config + ", " + value + ")");
            if (cmd == root) throw new ConfigException(OPTION + " goes after the subcommand, e.g. pose station " + OPTION + " FILE");
            config = Path.of(value);
        }
        CommandSpec spec = cmd.getCommandSpec();
        List<String> out = new ArrayList<>(Arrays.asList(args).subList(0, start));
        if (config != null) out.addAll(arguments(ConfigFile.read(config), spec, given));
        out.addAll(given);
        checkSecretFiles(spec, out.subList(start, out.size()));
        return config == null && out.size() == args.length ? args : out.toArray(String[]::new);
    }

    /** The file's entries as options of {@code spec}, leaving out those the command line {@code given} decides. */
    static List<String> arguments(ConfigFile file, CommandSpec spec, List<String> given) throws ConfigException {
        String where = "--config " + file.path();
        Set<OptionSpec> decided = new HashSet<>();
        for (OptionSpec o : named(spec, given)) {
            decided.add(o);
            for (ArgGroupSpec g = o.group(); g != null; g = g.parentGroup()) {
                if (g.exclusive()) decided.addAll(g.allOptionsNested());
            }
        }
        // Refused before anything else in it is looked at: a secret in a file others can read has leaked already.
        List<String> secrets = file.entries().keySet().stream().filter(k -> SECRET_KEY.matcher(k.toLowerCase(Locale.ROOT)).matches()).toList();
        if (!secrets.isEmpty()) {
            try {
                PrivateFiles.requireNotReadableByOthers(file.path(), "credentials (" + String.join(", ", secrets) + ")");
            } catch (IOException e) {
                throw new ConfigException("--config " + e.getMessage());
            }
        }
        Map<OptionSpec, String> keyOf = new LinkedHashMap<>();
        List<String> out = new ArrayList<>();
        for (Map.Entry<String, String> e : file.entries().entrySet()) {
            String key = e.getKey(), value = e.getValue();
            OptionSpec o = key.startsWith("-") ? null : spec.findOption(key);
            if (o == null || o.longestName().equals(OPTION)) {
                throw new ConfigException(where + ": '" + key + "' is not an option of " + spec.qualifiedName()
                        + " (keys are long option names without the dashes, e.g. camera = camera.json)");
            }
            String before = keyOf.put(o, key);
            if (before != null) throw new ConfigException(where + ": '" + before + "' and '" + key + "' are the same option " + o.longestName());
            if (value.isEmpty()) throw new ConfigException(where + ": '" + key + "' has no value");
            if (decided.contains(o)) continue;
            String name = o.longestName();
            if (o.arity().max() == 0) {
                switch (value.toLowerCase(Locale.ROOT)) {
                    case "true", "yes", "on" -> out.add(name);
                    case "false", "no", "off" -> { } // the option's default
                    default -> throw new ConfigException(where + ": '" + key + "' is a switch: true or false, not " + value);
                }
            } else if (o.isMultiValue()) {
                for (String v : value.split("\\s+")) out.add(name + "=" + relativeToFile(file, o, v)); // repeated option: values separated by blanks
            } else out.add(name + "=" + relativeToFile(file, o, value));
        }
        return out;
    }

    /** A relative path in the file means relative to the file's folder, wherever the program was started (a service's working directory is not the operator's). */
    private static String relativeToFile(ConfigFile file, OptionSpec o, String value) {
        Class<?> t = o.isMultiValue() && o.auxiliaryTypes().length > 0 ? o.auxiliaryTypes()[0] : o.type();
        if (t != Path.class && t != java.io.File.class) return value;
        Path p = Path.of(value), dir = file.path().toAbsolutePath().getParent();
        return p.isAbsolute() || dir == null ? value : dir.resolve(p).normalize().toString();
    }

    /** The options of {@code spec} that {@code args} names ({@code --x v} or {@code --x=v}), up to a {@code --}. */
    static Set<OptionSpec> named(CommandSpec spec, List<String> args) {
        Set<OptionSpec> named = new HashSet<>();
        for (String a : args) {
            if (a.equals("--")) break;
            if (!a.startsWith("-")) continue;
            int eq = a.indexOf('=');
            OptionSpec o = spec.findOption(eq > 0 ? a.substring(0, eq) : a);
            if (o != null) named.add(o);
        }
        return named;
    }

    /** A file of credentials named by an option (from the file or the command line) must not be readable by others either. */
    private static void checkSecretFiles(CommandSpec spec, List<String> args) throws ConfigException {
        for (int i = 0; i < args.size(); i++) {
            String a = args.get(i);
            if (a.equals("--")) break;
            int eq = a.indexOf('=');
            OptionSpec o = a.startsWith("--") ? spec.findOption(eq > 0 ? a.substring(0, eq) : a) : null;
            if (o == null || !SECRET_FILE_OPTION.matcher(o.longestName()).matches()) continue;
            String value = eq > 0 ? a.substring(eq + 1) : i + 1 < args.size() ? args.get(i + 1) : null;
            if (value == null) continue; // picocli reports the missing value
            Path file = Path.of(value);
            if (!java.nio.file.Files.exists(file)) continue; // the option's reader reports it
            try {
                PrivateFiles.requireNotReadableByOthers(file, "credentials (" + o.longestName() + ")");
            } catch (IOException e) {
                throw new ConfigException(o.longestName() + " " + e.getMessage());
            }
        }
    }

    /** Lists {@code --config FILE} in every subcommand's help; {@link #expand} consumes it before picocli parses. */
    public static void declare(CommandLine root) {
        for (CommandLine sub : new HashSet<>(root.getSubcommands().values())) {
            CommandSpec spec = sub.getCommandSpec();
            if (spec.findOption(OPTION) == null) {
                spec.addOption(OptionSpec.builder(OPTION).paramLabel("FILE").type(Path.class)
                        .description("Take options from FILE: key = value lines, key = the option's long name without --"
                                + " (e.g. camera = camera.json, quiet = true); options given here win over the file's.")
                        .setter(new CommandLine.Model.ISetter() {
                            @Override
                            public <T> T set(T value) {
                                if (value != null) throw new CommandLine.PicocliException(OPTION + " is read by PoseCommand.run, not by the parser");
                                return null;
                            }
                        }).build());
            }
            declare(sub);
        }
    }
}

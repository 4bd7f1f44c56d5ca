package org.autoid.pose.app.cli.config;

import java.io.IOException;
import java.io.Reader;
import java.nio.charset.MalformedInputException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.Map;
import java.util.Properties;

/**
 * A {@code --config} file: {@code key = value} lines in {@link Properties} syntax (UTF-8,
 * {@code #} comments), where a key is an option's long name without the dashes
 * ({@code camera = /etc/pose/camera.json}, {@code quiet = true}). Entries keep the file's order;
 * a key given twice is an error rather than the last one silently winning.
 */
public record ConfigFile(Path path, Map<String, String> entries) {

    public static ConfigFile read(Path path) throws ConfigException {
        Map<String, String> entries = new LinkedHashMap<>();
        StringBuilder twice = new StringBuilder();
        Properties p = new Properties() {
            @Override
            public synchronized Object put(Object key, Object value) {
                if (entries.putIfAbsent((String) key, ((String) value).strip()) != null) twice.append(twice.length() == 0 ? "" : ", ").append(key);
                return super.put(key, value);
            }
        };
        try (Reader r = Files.newBufferedReader(path, StandardCharsets.UTF_8)) {
            p.load(r);
        } catch (NoSuchFileException e) {
            throw new ConfigException("--config " + path + ": no such file");
        } catch (MalformedInputException e) {
            throw new ConfigException("--config " + path + ": not UTF-8 text");
        } catch (IOException | IllegalArgumentException e) { // IllegalArgumentException: a malformed \\uXXXX escape
            throw new ConfigException("--config " + path + ": cannot read: " + e.getMessage());
        }
        if (twice.length() > 0) throw new ConfigException("--config " + path + ": key given twice: " + twice);
        return new ConfigFile(path, Collections.unmodifiableMap(entries));
    }
}

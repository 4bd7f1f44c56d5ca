package org.autoid.pose.app.cli;

import picocli.CommandLine.IVersionProvider;

import java.io.IOException;
import java.io.InputStream;
import java.nio.charset.StandardCharsets;
import java.io.InputStreamReader;
import java.util.Properties;

/**
 * {@code pose --version}: the POM's version and the commit the jar was built from, which the
 * build writes into {@code org/autoid/pose/build.properties} (issue 19; pom.xml, antrun:
 * {@code version}, and {@code commit} = {@code git log -1 --format='%H %cI'}). A build outside
 * a git checkout has no commit: the line says so instead of the build failing.
 */
public final class BuildVersion implements IVersionProvider {
    static final String RESOURCE = "/org/autoid/pose/build.properties";

    @Override
    public String[] getVersion() {
        return new String[] {line(load())};
    }

    static Properties load() {
        Properties p = new Properties();
        try (InputStream in = BuildVersion.class.getResourceAsStream(RESOURCE)) {
            if (in != null) p.load(new InputStreamReader(in, StandardCharsets.UTF_8));
        } catch (IOException ignored) {
            // reported as unknown below
        }
        return p;
    }

    /** {@code pose 0.1.0-SNAPSHOT (commit 8590ef0e…, 2026-12-18T07:40:00+00:00)}. */
    static String line(Properties p) {
        String version = p.getProperty("version", "(unknown version)");
        String[] commit = p.getProperty("commit", "").strip().split("\\s+");
        if (!commit[0].matches("[0-9a-f]{40}")) return "pose " + version + " (commit unknown: built outside a git checkout)";
        return "pose " + version + " (commit " + commit[0] + (commit.length > 1 ? ", " + commit[1] : "") + ")";
    }
}

package org.autoid.pose.app.cli;

import picocli.CommandLine.IVersionProvider;

import java.io.IOException;
import java.io.InputStream;
import java.util.Properties;

/**
 * {@code pose --version}: the POM's version and the commit the jar was built from, as written by
 * git-commit-id-maven-plugin into {@code org/autoid/pose/git.properties} at build time (issue 19).
 * A build outside a git checkout has no commit: it says so instead of failing.
 */
public final class BuildVersion implements IVersionProvider {
    static final String RESOURCE = "/org/autoid/pose/git.properties";

    @Override
    public String[] getVersion() {
        return new String[] {line(load())};
    }

    static Properties load() {
        Properties p = new Properties();
        try (InputStream in = BuildVersion.class.getResourceAsStream(RESOURCE)) {
            if (in != null) p.load(in);
        } catch (IOException ignored) {
            // reported as unknown below
        }
        return p;
    }

    /** {@code pose 0.1.0-SNAPSHOT (commit 8590ef0e…, 2026-12-18T07:40:00Z)}. */
    static String line(Properties p) {
        String version = p.getProperty("git.build.version", "unknown version");
        String commit = p.getProperty("git.commit.id");
        if (commit == null || commit.isBlank()) return "pose " + version + " (commit unknown: built outside a git checkout)";
        StringBuilder s = new StringBuilder("pose ").append(version).append(" (commit ").append(commit);
        String time = p.getProperty("git.commit.time");
        if (time != null && !time.isBlank()) s.append(", ").append(time);
        return s.append(')').toString();
    }
}

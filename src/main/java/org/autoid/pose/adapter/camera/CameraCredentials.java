package org.autoid.pose.adapter.camera;

import java.io.IOException;
import java.net.URI;
import java.net.URISyntaxException;
import java.net.URLDecoder;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.PosixFilePermission;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.Set;

/**
 * A camera's user name and password (IP cameras nearly all ask for one). Never logged: {@link #toString()}
 * shows the user only, and {@link #withoutUserInfo(URI)} is what sources describe themselves with.
 *
 * <p>Where they come from, first found wins: the URL's user-info ({@code http://user:pass@host/...});
 * a credentials file (first line {@code user:password}, or the user on the first line and the password on
 * the second), which must not be readable by group or others (mode 0600 or 0400, as ssh insists for keys);
 * the environment ({@code POSE_CAMERA_USERNAME}, {@code POSE_CAMERA_PASSWORD}).
 */
public record CameraCredentials(String user, String password) {
    public static final String ENV_USER = "POSE_CAMERA_USERNAME", ENV_PASSWORD = "POSE_CAMERA_PASSWORD";

    public CameraCredentials {
        Objects.requireNonNull(user, "user");
        Objects.requireNonNull(password, "password");
    }

    @Override
    public String toString() {
        return "user '" + user + "' (password not shown)";
    }

    /**
     * The credentials for {@code uri}: its user-info, else {@code file} (may be null), else the environment;
     * null when none gives any.
     *
     * @throws IllegalArgumentException a credentials file that is unreadable, malformed or too open
     */
    public static CameraCredentials resolve(URI uri, Path file, Map<String, String> env) {
        CameraCredentials c = fromUserInfo(uri);
        if (c != null) return c;
        if (file != null) return fromFile(file);
        String u = env.get(ENV_USER), p = env.get(ENV_PASSWORD);
        if (u != null && !u.isEmpty()) return new CameraCredentials(u, p == null ? "" : p);
        return null;
    }

    /** From {@code user:password@} in the URL (percent-decoded), or null. */
    public static CameraCredentials fromUserInfo(URI uri) {
        String raw = uri.getRawUserInfo();
        if (raw == null || raw.isEmpty()) return null;
        int colon = raw.indexOf(':');
        String u = colon < 0 ? raw : raw.substring(0, colon), p = colon < 0 ? "" : raw.substring(colon + 1);
        return new CameraCredentials(decode(u), decode(p));
    }

    private static String decode(String s) {
        return URLDecoder.decode(s.replace("+", "%2B"), StandardCharsets.UTF_8);
    }

    /** Reads a credentials file; refuses one that group or others may read. */
    public static CameraCredentials fromFile(Path file) {
        try {
            try {
                Set<PosixFilePermission> perms = Files.getPosixFilePermissions(file);
                for (PosixFilePermission open : List.of(PosixFilePermission.GROUP_READ, PosixFilePermission.GROUP_WRITE,
                        PosixFilePermission.OTHERS_READ, PosixFilePermission.OTHERS_WRITE)) {
                    if (perms.contains(open))
                        throw new IllegalArgumentException("camera credentials file " + file + " is readable or writable by others ("
                                + java.nio.file.attribute.PosixFilePermissions.toString(perms) + "); chmod 600 it");
                }
            } catch (UnsupportedOperationException notPosix) {
                // Windows: ACLs, not mode bits; nothing to check here
            }
            List<String> lines = Files.readAllLines(file, StandardCharsets.UTF_8).stream().map(String::strip)
                    .filter(l -> !l.isEmpty() && !l.startsWith("#")).toList();
            if (lines.isEmpty()) throw new IllegalArgumentException("camera credentials file " + file + " is empty");
            String first = lines.get(0);
            int colon = first.indexOf(':');
            if (lines.size() == 1 && colon > 0) return new CameraCredentials(first.substring(0, colon), first.substring(colon + 1));
            if (lines.size() >= 2 && colon < 0) return new CameraCredentials(first, lines.get(1));
            throw new IllegalArgumentException("camera credentials file " + file
                    + ": expected one line 'user:password' or two lines (user, password)");
        } catch (IOException e) {
            throw new IllegalArgumentException("cannot read camera credentials file " + file + ": " + e.getMessage(), e);
        }
    }

    /** The URL as it may be shown and logged: without its user-info. */
    public static URI withoutUserInfo(URI uri) {
        if (uri.getRawUserInfo() == null) return uri;
        try {
            return new URI(uri.getScheme(), null, uri.getHost(), uri.getPort(), uri.getPath(), uri.getQuery(), uri.getFragment());
        } catch (URISyntaxException e) {
            return URI.create(uri.getScheme() + "://" + uri.getHost());
        }
    }
}

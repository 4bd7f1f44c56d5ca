package org.autoid.pose.adapter.files;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.PosixFileAttributeView;
import java.nio.file.attribute.PosixFilePermission;
import java.nio.file.attribute.PosixFilePermissions;
import java.util.Set;

/**
 * Files that hold secrets (MQTT credentials) must not be readable by others: the same rule as
 * ssh's private keys, so a password never leaks to every account on a shared station PC. Group
 * read stays allowed: the package installs such files {@code root:pose 0640} for the service user.
 */
public final class PrivateFiles {
    private PrivateFiles() {}

    /**
     * @param what what the file holds, for the message (e.g. "MQTT credentials (key mqtt-password)")
     * @throws IOException naming the file, its mode and the fix, when others may read it
     */
    public static void requireNotReadableByOthers(Path file, String what) throws IOException {
        if (!Files.getFileStore(file).supportsFileAttributeView(PosixFileAttributeView.class)) return; // no POSIX modes (Windows): nothing to check
        Set<PosixFilePermission> perms = Files.getPosixFilePermissions(file);
        if (perms.contains(PosixFilePermission.OTHERS_READ)) {
            throw new IOException(file + " holds " + what + " but is readable by others (mode "
                    + PosixFilePermissions.toString(perms) + "); refused: run chmod o-rwx " + file);
        }
    }
}

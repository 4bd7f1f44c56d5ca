package org.autoid.pose.adapter.image;

import java.io.IOException;
import java.nio.file.Path;

/** An image file could not be read: the message names the file and the problem. */
public class ImageReadException extends IOException {
    private final transient Path file;

    public ImageReadException(Path file, String problem) { this(file, problem, null); }

    public ImageReadException(Path file, String problem, Throwable cause) {
        super("cannot read image " + file + ": " + problem, cause);
        this.file = file;
    }

    public Path file() { return file; }
}

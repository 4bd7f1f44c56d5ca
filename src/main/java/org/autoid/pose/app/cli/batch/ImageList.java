package org.autoid.pose.app.cli.batch;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.stream.Stream;

/**
 * The batch's inputs: image files as given, and the PNG, JPEG and BMP files directly inside each
 * folder given, sorted by name (folders are not descended into).
 */
public final class ImageList {
    private ImageList() {}

    public static boolean isImageName(Path p) {
        String n = p.getFileName().toString().toLowerCase(Locale.ROOT);
        return n.endsWith(".png") || n.endsWith(".jpg") || n.endsWith(".jpeg") || n.endsWith(".bmp");
    }

    /** Expands folders; a path that does not exist is kept so that it gets its own error line. */
    public static List<Path> expand(List<Path> paths) throws IOException {
        List<Path> out = new ArrayList<>();
        for (Path p : paths) {
            if (Files.isDirectory(p)) {
                try (Stream<Path> s = Files.list(p)) {
                    s.filter(f -> Files.isRegularFile(f) && isImageName(f)).sorted().forEach(out::add);
                }
            } else out.add(p);
        }
        return out;
    }
}

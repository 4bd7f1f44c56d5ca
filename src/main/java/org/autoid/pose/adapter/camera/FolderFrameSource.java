package org.autoid.pose.adapter.camera;

import org.autoid.pose.adapter.image.ImageFiles;
import org.autoid.pose.core.vision.image.RgbU8;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Instant;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.function.IntFunction;
import java.util.stream.Stream;

/**
 * Frames from image files (PNG, JPEG, BMP; a folder is listed in name order) or from images held
 * in memory, at a set rate, looping or once. Files are decoded at grab time, so a corrupt file is
 * one {@link FrameSourceException.Kind#CORRUPT_FRAME} and the next file follows. Once (no loop),
 * the grab after the last image throws {@link FrameSourceException.Kind#CLOSED}.
 */
public final class FolderFrameSource implements FrameSource {
    private final String description;
    private final int count;
    private final IntFunction<RgbU8> loader; // may throw UncheckedIOException
    private final List<String> names;
    private final boolean loop;
    /** Image files are stills; images handed in from memory (a benchmark's pre-rendered feed) are frames of a live feed. */
    private final boolean stills;
    private final Pacer pacer;
    private int index;
    private long seq;
    private volatile boolean closed;

    private FolderFrameSource(String description, List<String> names, IntFunction<RgbU8> loader, double fps, boolean loop, boolean stills) {
        if (names.isEmpty()) throw new IllegalArgumentException(description + ": no frames");
        this.description = description;
        this.names = names;
        this.count = names.size();
        this.loader = loader;
        this.loop = loop;
        this.stills = stills;
        this.pacer = new Pacer(fps);
    }

    /** The images in {@code dir} (or the single file), in name order. */
    public static FolderFrameSource of(Path dirOrFile, double fps, boolean loop) throws IOException {
        List<Path> files = list(dirOrFile);
        if (files.isEmpty()) throw new IOException(dirOrFile + " holds no PNG, JPEG or BMP images");
        List<String> names = files.stream().map(Path::toString).toList();
        return new FolderFrameSource("frames " + dirOrFile, names, i -> {
            try {
                return ImageFiles.read(files.get(i));
            } catch (IOException e) {
                throw new java.io.UncheckedIOException(e);
            }
        }, fps, loop, true);
    }

    /** Images already in memory (e.g. pre-rendered for a benchmark); they are handed out as they are. */
    public static FolderFrameSource ofImages(List<RgbU8> images, double fps, boolean loop) {
        List<RgbU8> copy = List.copyOf(images);
        List<String> names = new ArrayList<>();
        for (int i = 0; i < copy.size(); i++) names.add(null);
        return new FolderFrameSource(copy.size() + " images in memory", names, copy::get, fps, loop, false);
    }

    static List<Path> list(Path p) throws IOException {
        if (!Files.exists(p)) throw new IOException(p + " does not exist");
        if (!Files.isDirectory(p)) return List.of(p);
        try (Stream<Path> s = Files.list(p)) {
            return s.filter(Files::isRegularFile).filter(f -> {
                String n = f.getFileName().toString().toLowerCase(Locale.ROOT);
                return n.endsWith(".png") || n.endsWith(".jpg") || n.endsWith(".jpeg") || n.endsWith(".bmp");
            }).sorted().toList();
        }
    }

    @Override
    public String describe() {
        return description;
    }

    @Override
    public Frame grab() throws FrameSourceException, InterruptedException {
        if (closed) throw new FrameSourceException(FrameSourceException.Kind.CLOSED, description + " is closed");
        if (!loop && index >= count) throw new FrameSourceException(FrameSourceException.Kind.CLOSED, description + ": all " + count + " frames sent");
        pacer.awaitNext();
        int i = index % count;
        index++;
        long s = ++seq;
        long t0 = System.nanoTime();
        RgbU8 img;
        try {
            img = loader.apply(i);
        } catch (RuntimeException e) {
            Throwable c = e instanceof java.io.UncheckedIOException u ? u.getCause() : e;
            throw new FrameSourceException(FrameSourceException.Kind.CORRUPT_FRAME,
                    "frame " + s + (names.get(i) != null ? " (" + names.get(i) + ")" : "") + ": " + c.getMessage(), c);
        }
        long t1 = System.nanoTime();
        return new Frame(img, s, Instant.now(), t1, (t1 - t0) / 1e6, names.get(i), stills);
    }

    @Override
    public void close() {
        closed = true;
    }
}

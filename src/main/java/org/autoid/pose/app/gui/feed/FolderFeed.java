package org.autoid.pose.app.gui.feed;

import org.autoid.pose.adapter.image.ImageFiles;
import org.autoid.pose.app.gui.model.FrameSink;
import org.autoid.pose.core.autoid.ObjectInfo;
import org.autoid.pose.core.geometry.CameraParams;
import org.autoid.pose.core.vision.image.RgbU8;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.stream.Stream;

/**
 * Camera source "folder of frames": plays the folder's PNG files in name order, in a loop, at most
 * {@code fps} a second, through the same detector and pose finder as the simulator. A folder that
 * is missing, unreadable or holds no PNG, and a frame that cannot be read, are reported through
 * {@link FrameSink#error} and the camera state; the thread never throws.
 */
public final class FolderFeed implements Feed {
    private final FrameSink sink;
    private final ObjectInfo info;
    private final Path folder;
    private volatile CameraParams camera;
    private final PacedThread thread;
    private List<Path> files;
    private FrameProcessor proc;
    private int next;

    public FolderFeed(FrameSink sink, ObjectInfo info, CameraParams camera, Path folder, double fps) {
        this.sink = sink; this.info = info; this.camera = camera; this.folder = folder;
        this.thread = new PacedThread("gui-folder-feed", fps);
    }

    @Override public void setCamera(CameraParams cam) { camera = cam; }

    /** The folder's PNG frames in name order, or an exception whose message says what is wrong. */
    public static List<Path> frames(Path folder) throws IOException {
        if (!Files.exists(folder)) throw new IOException("folder " + folder + " does not exist");
        if (!Files.isDirectory(folder)) throw new IOException(folder + " is not a folder");
        List<Path> pngs;
        try (Stream<Path> s = Files.list(folder)) {
            pngs = s.filter(p -> p.getFileName().toString().toLowerCase(Locale.ROOT).endsWith(".png") && Files.isRegularFile(p))
                    .sorted().toList();
        }
        if (pngs.isEmpty()) throw new IOException("folder " + folder + " holds no .png frames");
        return pngs;
    }

    @Override
    public void start() { thread.start(this::open, this::step); }

    private boolean open() {
        try {
            files = frames(folder);
        } catch (IOException | RuntimeException e) {
            sink.error("camera source: " + e.getMessage());
            sink.cameraState("camera: folder error");
            return false;
        }
        sink.objectInfo(info);
        sink.readerState("reader: none (folder source)");
        sink.readerField(List.of());
        sink.error(null);
        proc = new FrameProcessor(camera);
        return true;
    }

    private void step() {
        long t0 = System.nanoTime();
        Path f = files.get(next);
        try {
            RgbU8 img = ImageFiles.read(f);
            long read = System.nanoTime();
            proc.setCamera(camera);
            sink.accept(proc.process(img, info, "read", read - t0, f.getFileName().toString(), null));
            sink.cameraState("camera: folder " + folder + " — " + f.getFileName() + " (" + (next + 1) + "/" + files.size() + ")");
        } catch (Exception e) {
            sink.error("camera source: cannot read " + f.getFileName() + ": " + e.getMessage());
        }
        next = (next + 1) % files.size();
    }

    @Override
    public void close() { thread.close(); }
}

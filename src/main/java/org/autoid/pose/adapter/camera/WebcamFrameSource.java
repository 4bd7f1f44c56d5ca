package org.autoid.pose.adapter.camera;

import com.github.sarxos.webcam.Webcam;
import org.autoid.pose.adapter.image.AwtImages;
import org.autoid.pose.core.vision.image.RgbU8;

import java.awt.Dimension;
import java.awt.image.BufferedImage;
import java.time.Duration;
import java.time.Instant;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;

/**
 * A real camera through sarxos webcam-capture 0.3.12 (its default driver: V4L2 through BridJ on
 * Linux, which needs Debian's {@code libv4l-0} at run time; DirectShow on Windows, AVFoundation on
 * macOS). Every call into the library is made here and only when a camera is asked for, so the
 * library's static initialisation (which loads native code) never runs when the station uses
 * another source. Whatever it throws — a missing native library is an {@link Error}, not an
 * exception — becomes a {@link FrameSourceException} with a message that says what to install.
 */
public final class WebcamFrameSource implements FrameSource {
    /** The Debian package whose {@code libv4l2.so.0} the default driver loads (the .deb recommends it). */
    public static final String DEBIAN_PACKAGE = "libv4l-0";
    public static final Duration DISCOVERY_TIMEOUT = Duration.ofSeconds(5);

    static {
        // BridJ (under webcam-capture's default driver) prints its native-loading trouble to stderr
        // unless told to be quiet; the failure still reaches us as a Throwable and one clear line.
        if (System.getProperty("bridj.quiet") == null) System.setProperty("bridj.quiet", "true");
    }

    private final Webcam webcam;
    private final String description;
    private long seq;
    private volatile boolean closed;

    private WebcamFrameSource(Webcam webcam, String description) {
        this.webcam = webcam;
        this.description = description;
    }

    /** The cameras the driver sees, as {@code "index: name [WxH, ...]"}. */
    public static List<String> listDevices() throws FrameSourceException {
        List<Webcam> cams = webcams();
        List<String> out = new ArrayList<>();
        for (int i = 0; i < cams.size(); i++) {
            Webcam w = cams.get(i);
            String sizes;
            try {
                sizes = Arrays.toString(Arrays.stream(w.getViewSizes()).map(d -> d.width + "x" + d.height).toArray());
            } catch (Throwable t) {
                sizes = "[sizes unknown]";
            }
            out.add(i + ": " + w.getName() + " " + sizes);
        }
        return out;
    }

    /**
     * Opens camera {@code index} (0 = the first) at {@code width}×{@code height} (0, 0 = the
     * driver's default; a size the camera does not list is requested as a custom size).
     */
    public static WebcamFrameSource open(int index, int width, int height) throws FrameSourceException {
        List<Webcam> cams = webcams();
        if (cams.isEmpty()) throw new FrameSourceException(FrameSourceException.Kind.UNAVAILABLE, "no camera found" + hint());
        if (index < 0 || index >= cams.size())
            throw new FrameSourceException(FrameSourceException.Kind.UNAVAILABLE, "no camera " + index + "; there are " + cams.size()
                    + " (0.." + (cams.size() - 1) + ")");
        Webcam w = cams.get(index);
        try {
            if (width > 0 && height > 0) {
                Dimension d = new Dimension(width, height);
                boolean listed = Arrays.asList(w.getViewSizes()).contains(d);
                if (!listed) w.setCustomViewSizes(new Dimension[] {d});
                w.setViewSize(d);
            }
            if (!w.open()) throw new FrameSourceException(FrameSourceException.Kind.UNAVAILABLE, "camera " + index + " (" + w.getName() + ") did not open");
            Dimension d = w.getViewSize();
            return new WebcamFrameSource(w, "webcam " + index + " " + w.getName() + " " + d.width + "x" + d.height);
        } catch (FrameSourceException e) {
            throw e;
        } catch (Throwable t) {
            throw new FrameSourceException(FrameSourceException.Kind.UNAVAILABLE, "camera " + index + " cannot be opened: " + t + hint(), t);
        }
    }

    /**
     * On Linux the default driver's native grabber links against {@code libv4l2.so.0} (Debian's
     * {@code libv4l-0}); without it the library prints native errors and stack traces on its own.
     * Looking for the file first gives one clear message instead.
     */
    static boolean v4lMissing() {
        String os = System.getProperty("os.name", "").toLowerCase(java.util.Locale.ROOT);
        if (!os.contains("linux")) return false;
        for (String dir : new String[] {"/usr/lib", "/lib", "/usr/lib64", "/lib64", "/usr/local/lib"}) {
            java.nio.file.Path d = java.nio.file.Path.of(dir);
            if (java.nio.file.Files.exists(d.resolve("libv4l2.so.0"))) return false;
            try (var s = java.nio.file.Files.list(d)) {
                if (s.anyMatch(sub -> java.nio.file.Files.exists(sub.resolve("libv4l2.so.0")))) return false;
            } catch (java.io.IOException | RuntimeException ignored) {
                // not there
            }
        }
        return true;
    }

    private static List<Webcam> webcams() throws FrameSourceException {
        if (v4lMissing()) {
            throw new FrameSourceException(FrameSourceException.Kind.UNAVAILABLE,
                    "webcam-capture needs libv4l2.so.0 (Debian package " + DEBIAN_PACKAGE + "), which is not installed" + hint());
        }
        try {
            return Webcam.getWebcams(DISCOVERY_TIMEOUT.toMillis());
        } catch (Throwable t) { // UnsatisfiedLinkError, NoClassDefFoundError, ExceptionInInitializerError, WebcamException, TimeoutException
            Throwable root = t;
            while (root.getCause() != null && root.getCause() != root) root = root.getCause();
            throw new FrameSourceException(FrameSourceException.Kind.UNAVAILABLE,
                    "webcam-capture cannot list cameras: " + root + hint(), t);
        }
    }

    private static String hint() {
        String os = System.getProperty("os.name", "").toLowerCase(java.util.Locale.ROOT);
        if (!os.contains("linux")) return "";
        return v4lMissing() ? " (on Debian/Ubuntu: sudo apt-get install libv4l-0)"
                : " (check that /dev/video* exists and that you are in the 'video' group)";
    }

    @Override
    public String describe() {
        return description;
    }

    @Override
    public Frame grab() throws FrameSourceException {
        if (closed) throw new FrameSourceException(FrameSourceException.Kind.CLOSED, description + " is closed");
        long t0 = System.nanoTime();
        BufferedImage bi;
        try {
            if (!webcam.isOpen() && !webcam.open()) throw new IllegalStateException("camera did not reopen");
            bi = webcam.getImage(); // blocks until the next frame from the device
        } catch (Throwable t) {
            throw new FrameSourceException(FrameSourceException.Kind.LOST, description + ": " + t, t);
        }
        long s = ++seq;
        if (bi == null) throw new FrameSourceException(FrameSourceException.Kind.LOST, description + ": no image (camera unplugged?)");
        RgbU8 img = AwtImages.toRgb(bi);
        long t1 = System.nanoTime();
        return new Frame(img, s, Instant.now(), t1, (t1 - t0) / 1e6);
    }

    @Override
    public void close() {
        if (closed) return;
        closed = true;
        try {
            webcam.close();
        } catch (Throwable ignored) {
            // closing a camera that has gone away
        }
    }

}

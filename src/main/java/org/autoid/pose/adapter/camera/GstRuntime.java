package org.autoid.pose.adapter.camera;

import org.freedesktop.gstreamer.ElementFactory;
import org.freedesktop.gstreamer.Gst;
import org.freedesktop.gstreamer.Version;

import java.util.ArrayList;
import java.util.List;

/**
 * The system's GStreamer (Debian's 1.22) through gst1-java-core's JNA bindings: initialised once, on
 * first use only (no other source loads native GStreamer code), and checked for the elements a pipeline
 * needs so that a missing library or plugin is one clear line naming the Debian packages, not a JNA
 * stack trace.
 */
public final class GstRuntime {
    /** What brings the pieces the station uses: core + base (decodebin, videoconvert, appsink), good (rtspsrc, RTP depayloaders, v4l2src, jpegdec), bad (H.265/JPEG parsers), libav (H.264/H.265 decoders). */
    public static final String DEBIAN_PACKAGES = "gstreamer1.0-plugins-base gstreamer1.0-plugins-good gstreamer1.0-plugins-bad gstreamer1.0-libav";
    public static final String INSTALL_HINT = "on Debian/Ubuntu: sudo apt-get install " + DEBIAN_PACKAGES;

    private static String failure; // null = initialised (or not tried yet: see tried)
    private static boolean tried;

    private GstRuntime() {}

    /** Initialises GStreamer once; UNAVAILABLE with the packages to install when it cannot be loaded. */
    public static synchronized void init() throws FrameSourceException {
        if (!tried) {
            tried = true;
            try {
                if (!Gst.isInitialized()) Gst.init(Version.of(1, 14), "pose-station");
            } catch (Throwable t) { // UnsatisfiedLinkError, NoClassDefFoundError, GstException
                Throwable root = t;
                while (root.getCause() != null && root.getCause() != root) root = root.getCause();
                failure = "GStreamer 1.x cannot be loaded (" + root.getClass().getSimpleName() + ": " + root.getMessage() + "); " + INSTALL_HINT;
            }
        }
        if (failure != null) throw new FrameSourceException(FrameSourceException.Kind.UNAVAILABLE, failure);
    }

    /** The GStreamer version, e.g. {@code 1.22.0}, or why there is none. */
    public static String version() {
        try {
            init();
            return Gst.getVersionString();
        } catch (FrameSourceException e) {
            return e.getMessage();
        }
    }

    /** UNAVAILABLE naming the elements of {@code names} this GStreamer does not have, and the packages. */
    public static void require(List<String> names, String what) throws FrameSourceException {
        init();
        List<String> missing = new ArrayList<>();
        for (String n : names) {
            try {
                if (ElementFactory.find(n) == null) missing.add(n);
            } catch (IllegalArgumentException notThere) { // gst1-java-core throws for an unknown factory
                missing.add(n);
            }
        }
        if (!missing.isEmpty())
            throw new FrameSourceException(FrameSourceException.Kind.UNAVAILABLE, what + ": GStreamer has no element "
                    + String.join(", ", missing) + "; " + INSTALL_HINT);
    }
}

package org.autoid.pose.adapter.camera;

import org.freedesktop.gstreamer.ElementFactory;
import org.junit.jupiter.api.Assertions;
import org.junit.jupiter.api.Assumptions;

import java.util.ArrayList;
import java.util.List;

/** Skips (or under CI=true fails) a test when GStreamer, its elements or the RTSP server library are missing. */
public final class GstTesting {
    private GstTesting() {}

    public static void requireGstreamer(String... elements) {
        String why = null;
        try {
            GstRuntime.init();
            List<String> missing = new ArrayList<>();
            for (String e : elements) {
                try {
                    if (ElementFactory.find(e) == null) missing.add(e);
                } catch (IllegalArgumentException notThere) {
                    missing.add(e);
                }
            }
            if (!missing.isEmpty()) why = "GStreamer elements " + missing + " are missing";
        } catch (FrameSourceException e) {
            why = e.getMessage();
        }
        if (why == null) {
            try {
                com.sun.jna.NativeLibrary.getInstance("gstrtspserver-1.0");
            } catch (UnsatisfiedLinkError e) {
                why = "the GStreamer RTSP server library (Debian libgstrtspserver-1.0-0) is missing";
            }
        }
        if (why == null) return;
        String msg = why + "; install them (Debian: see .ci/run) to run this test";
        if ("true".equalsIgnoreCase(System.getenv("CI"))) Assertions.fail("CI=true and " + msg);
        Assumptions.abort("skipped: " + msg);
    }
}

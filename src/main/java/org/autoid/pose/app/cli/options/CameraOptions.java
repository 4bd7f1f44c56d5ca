package org.autoid.pose.app.cli.options;

import org.autoid.pose.adapter.files.CameraFile;
import org.autoid.pose.core.geometry.CameraParams;
import org.autoid.pose.station.CameraChoice;
import picocli.CommandLine.ArgGroup;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;

import java.io.IOException;
import java.net.URI;
import java.nio.file.Path;

/**
 * The camera: a webcam, a folder of frames, an MJPEG stream or the simulated rig (one of them),
 * the camera parameters file, the frame size and the frame rate.
 */
public final class CameraOptions {
    @Spec(Spec.Target.MIXEE) CommandSpec mixee;

    static final class Source {
        @Option(names = "--camera-device", paramLabel = "N", description = "Webcam N (webcam-capture; needs libv4l-0 on Linux).") Integer device;
        @Option(names = "--frames", paramLabel = "DIR", description = "Image files (a folder, in name order, looping unless --once).") Path frames;
        @Option(names = "--mjpeg", paramLabel = "URL", description = "MJPEG stream over HTTP (multipart/x-mixed-replace).") URI mjpeg;
        @Option(names = "--sim", description = "Simulated camera and reader sharing one scene (the default).") boolean sim;
        @Option(names = "--list-cameras", description = "List the webcams and exit.") boolean listCameras;
    }

    @ArgGroup(exclusive = true)
    Source source;

    @Option(names = "--camera", paramLabel = "FILE", description = "Camera JSON (geometry.md). Default: the paper's rig at --size.")
    Path cameraFile;

    @Option(names = "--size", paramLabel = "WxH", defaultValue = "320x240", converter = FrameSize.Converter.class,
            description = "Simulated / webcam frame size (default ${DEFAULT-VALUE}).")
    FrameSize size;

    private double fps = 15;

    @Option(names = "--fps", paramLabel = "FPS", defaultValue = "15",
            description = "Rate of the simulated camera and of --frames (default ${DEFAULT-VALUE}; --bench: 30).")
    void fps(double v) {
        if (!(v >= 0)) throw UsageErrors.of(mixee, "--fps must be >= 0, was " + v);
        fps = v;
    }

    @Option(names = "--once", description = "--frames: play the folder once, then stop.")
    boolean once;

    public boolean listCameras() {
        return source != null && source.listCameras;
    }

    /** True for the simulated rig (the default when no camera is named). */
    public boolean simulated() {
        return source == null || (source.device == null && source.frames == null && source.mjpeg == null);
    }

    /** A folder played once (the station then waits for its tag before the first frame). */
    public boolean folderOnce() {
        return source != null && source.frames != null && once;
    }

    public FrameSize size() {
        return size;
    }

    public double fps() {
        return fps;
    }

    /** Whether {@code --fps} was typed (the station bench has its own default). */
    public boolean fpsGiven() {
        return mixee.commandLine().getParseResult().hasMatchedOption("--fps");
    }

    /** The {@code --camera} file's parameters, or null without one. A bad file is a usage error naming it. */
    public CameraParams cameraParams() {
        if (cameraFile == null) return null;
        try {
            return CameraFile.read(cameraFile);
        } catch (IOException | RuntimeException e) {
            throw UsageErrors.of(mixee, e.getMessage());
        }
    }

    /**
     * The chosen camera; the simulated rig renders through {@code params} when given (its frame
     * size then is the file's), else through the paper's rig at {@code --size}.
     */
    public CameraChoice choice(CameraParams params) {
        FrameSize s = size;
        if (source != null && source.frames != null) return new CameraChoice.Folder(source.frames, fps, !once);
        if (source != null && source.mjpeg != null) return new CameraChoice.Mjpeg(source.mjpeg);
        if (source != null && source.device != null) return new CameraChoice.Webcam(source.device, s.width(), s.height());
        return CameraChoice.simulatedRig(s.width(), s.height(), fps).withCamera(params);
    }
}

package org.autoid.pose.app.cli.options;

import org.autoid.pose.adapter.camera.GstFrameSource;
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
 * The camera: a webcam, a folder of frames, an IP camera by URL (MJPEG or RTSP), a GStreamer
 * pipeline or the simulated rig (one of them), the camera parameters file, the frame size and the
 * frame rate.
 */
public final class CameraOptions {
    @Spec(Spec.Target.MIXEE) CommandSpec mixee;

    static final class Source {
        @Option(names = "--camera-device", paramLabel = "N", description = "Webcam N (webcam-capture; needs libv4l-0 on Linux).") Integer device;
        @Option(names = "--frames", paramLabel = "DIR", description = "Image files (a folder, in name order, looping unless --once).") Path frames;
        @Option(names = "--camera-url", paramLabel = "URL", description = {"IP camera: http(s)://... MJPEG, or rtsp://... H.264/H.265/MJPEG "
                + "(GStreamer). Password: user:password@ in the URL, --camera-credentials, or POSE_CAMERA_USERNAME / POSE_CAMERA_PASSWORD."}) URI url;
        @Option(names = "--mjpeg", paramLabel = "URL", description = "The same as --camera-url (the older name).")
        void mjpeg(URI u) {
            url = u;
        }
        @Option(names = "--camera-pipeline", paramLabel = "PIPELINE", description = {"GStreamer pipeline giving the frames, e.g. "
                + "\"v4l2src device=/dev/video0 ! image/jpeg,width=1280,height=720,framerate=30/1 ! jpegdec\" (the station's sink is appended)."}) String pipeline;
        @Option(names = "--sim", description = "Simulated camera and reader sharing one scene (the default).") boolean sim;
        @Option(names = "--list-cameras", description = "List the webcams and exit.") boolean listCameras;
    }

    @ArgGroup(exclusive = true)
    Source source;

    @Option(names = "--camera", paramLabel = "FILE", description = "Camera JSON (geometry.md). Default: the paper's rig at --size.")
    Path cameraFile;

    @Option(names = "--camera-credentials", paramLabel = "FILE",
            description = "--camera-url: a file 'user:password' (or user and password on two lines), chmod 600.")
    Path credentials;

    @Option(names = "--rtsp-transport", paramLabel = "tcp|udp", defaultValue = "tcp",
            description = "--camera-url rtsp://: RTP over the RTSP connection (tcp, the default) or over UDP.")
    String rtspTransport;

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
        return source == null || (source.device == null && source.frames == null && source.url == null && source.pipeline == null);
    }

    /** A folder played once (the station then waits for its tag before the first frame). */
    public boolean folderOnce() {
        return source != null && source.frames != null && once;
    }

    private GstFrameSource.Transport transport() {
        return switch (rtspTransport.toLowerCase(java.util.Locale.ROOT)) {
            case "tcp" -> GstFrameSource.Transport.TCP;
            case "udp" -> GstFrameSource.Transport.UDP;
            default -> throw UsageErrors.of(mixee, "--rtsp-transport is tcp or udp, not " + rtspTransport);
        };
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
        if (source != null && source.url != null) return new CameraChoice.Url(source.url, credentials, transport());
        if (source != null && source.pipeline != null) {
            if (source.pipeline.isBlank()) throw UsageErrors.of(mixee, "--camera-pipeline is empty");
            return new CameraChoice.Pipeline(source.pipeline);
        }
        if (source != null && source.device != null) return new CameraChoice.Webcam(source.device, s.width(), s.height());
        return CameraChoice.simulatedRig(s.width(), s.height(), fps).withCamera(params);
    }
}

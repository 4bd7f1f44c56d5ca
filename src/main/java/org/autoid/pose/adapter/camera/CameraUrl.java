package org.autoid.pose.adapter.camera;

import java.net.URI;
import java.nio.file.Path;
import java.util.Locale;

/** An IP camera by its URL: {@code http(s)://} is MJPEG ({@link MjpegFrameSource}), {@code rtsp(s)://} goes through GStreamer ({@link GstFrameSource}). */
public final class CameraUrl {
    private CameraUrl() {}

    /**
     * Opens (lazily: the first grab connects) the camera at {@code url}, with credentials from its
     * user-info, {@code credentialsFile} (may be null) or the environment ({@link CameraCredentials#resolve}).
     *
     * @throws IllegalArgumentException another scheme, or a credentials file that is unreadable, malformed or too open
     */
    public static FrameSource open(URI url, Path credentialsFile, GstFrameSource.Transport transport) {
        String s = url.getScheme() == null ? "" : url.getScheme().toLowerCase(Locale.ROOT);
        CameraCredentials c;
        switch (s) {
            case "http", "https" -> {
                c = CameraCredentials.resolve(url, credentialsFile, System.getenv());
                return new MjpegFrameSource(url, c, null, MjpegFrameSource.DEFAULT_CONNECT_TIMEOUT, MjpegFrameSource.DEFAULT_READ_TIMEOUT,
                        java.time.Duration.ofMillis(200), java.time.Duration.ofSeconds(5));
            }
            case "rtsp", "rtsps" -> {
                c = CameraCredentials.resolve(url, credentialsFile, System.getenv());
                return GstFrameSource.rtsp(url, c, transport);
            }
            default -> throw new IllegalArgumentException("camera URL must be http(s):// (MJPEG) or rtsp(s):// (RTSP), not "
                    + CameraCredentials.withoutUserInfo(url));
        }
    }
}

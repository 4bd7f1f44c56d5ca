package org.autoid.pose.adapter.camera;

import com.sun.jna.Library;
import com.sun.jna.Native;
import com.sun.jna.Pointer;

/**
 * A real RTSP server for the tests: Debian's GStreamer RTSP server library ({@code libgstrtspserver-1.0-0}),
 * called through JNA from a child JVM so that a test can kill it (SIGKILL) and start it again. ffmpeg cannot
 * take this role: its RTSP muxer is a client that ANNOUNCEs to a server, and {@code -rtsp_flags listen}
 * only works for input (it accepts a stream being pushed, not a player's DESCRIBE/PLAY).
 *
 * <p>{@code main(port, mount, launch [, user, password])}: serves {@code rtsp://127.0.0.1:port/mount} with
 * one media pipeline per client built from {@code launch} (gst-rtsp-server's launch syntax, payloader
 * {@code pay0}); with a user and password, RTSP Basic authentication is required. Prints {@code READY}
 * once listening, then runs until killed.
 */
public final class RtspTestServer implements AutoCloseable {
    static final long G_TYPE_BOOLEAN = 5 << 2, G_TYPE_STRING = 16 << 2;

    private final Process process;
    public final int port;
    public final String mount;

    private RtspTestServer(Process process, int port, String mount) {
        this.process = process;
        this.port = port;
        this.mount = mount;
    }

    /**
     * Starts a server process on 127.0.0.1:port and waits (up to 60 s) until it listens.
     *
     * @param credentials {@code {user, password}} to require RTSP Basic authentication, or null
     */
    public static RtspTestServer start(int port, String mount, String launch, String[] credentials, java.nio.file.Path log) throws Exception {
        java.util.List<String> cmd = new java.util.ArrayList<>(java.util.List.of(
                java.nio.file.Path.of(System.getProperty("java.home"), "bin", "java").toString(),
                "-cp", System.getProperty("java.class.path"), RtspTestServer.class.getName(), Integer.toString(port), mount, launch));
        if (credentials != null) cmd.addAll(java.util.List.of(credentials));
        Process p = new ProcessBuilder(cmd).redirectErrorStream(true).redirectOutput(log.toFile()).start();
        long deadline = System.nanoTime() + 60_000_000_000L;
        while (System.nanoTime() < deadline) {
            String out = java.nio.file.Files.exists(log) ? java.nio.file.Files.readString(log) : "";
            if (out.contains("READY")) return new RtspTestServer(p, port, mount);
            if (!p.isAlive() || out.contains("FAILED")) break;
            Thread.sleep(50);
        }
        p.destroyForcibly();
        throw new IllegalStateException("RTSP test server did not start: " + java.nio.file.Files.readString(log));
    }

    public java.net.URI uri() {
        return java.net.URI.create("rtsp://127.0.0.1:" + port + mount);
    }

    /** SIGKILL: the stream is cut as by a camera losing power. */
    public void kill() throws InterruptedException {
        process.destroyForcibly();
        process.waitFor(30, java.util.concurrent.TimeUnit.SECONDS);
    }

    @Override
    public void close() throws InterruptedException {
        kill();
    }

    interface GstLib extends Library {
        void gst_init(Pointer argc, Pointer argv);
    }

    interface GLib extends Library {
        Pointer g_main_loop_new(Pointer context, boolean running);

        void g_main_loop_run(Pointer loop);
    }

    interface RtspLib extends Library {
        Pointer gst_rtsp_server_new();

        void gst_rtsp_server_set_address(Pointer server, String address);

        void gst_rtsp_server_set_service(Pointer server, String service);

        Pointer gst_rtsp_server_get_mount_points(Pointer server);

        Pointer gst_rtsp_media_factory_new();

        void gst_rtsp_media_factory_set_launch(Pointer factory, String launch);

        void gst_rtsp_media_factory_set_shared(Pointer factory, boolean shared);

        void gst_rtsp_media_factory_add_role(Pointer factory, String role, Object... fields);

        void gst_rtsp_mount_points_add_factory(Pointer mounts, String path, Pointer factory);

        int gst_rtsp_server_attach(Pointer server, Pointer context);

        Pointer gst_rtsp_auth_new();

        String gst_rtsp_auth_make_basic(String user, String password);

        Pointer gst_rtsp_token_new(String firstField, Object... rest);

        void gst_rtsp_auth_add_basic(Pointer auth, String basic, Pointer token);

        void gst_rtsp_server_set_auth(Pointer server, Pointer auth);
    }

    public static void main(String[] args) {
        String port = args[0], mount = args[1], launch = args[2];
        GstLib gst = Native.load("gstreamer-1.0", GstLib.class);
        GLib glib = Native.load("glib-2.0", GLib.class);
        RtspLib rtsp = Native.load("gstrtspserver-1.0", RtspLib.class);
        gst.gst_init(null, null);
        Pointer server = rtsp.gst_rtsp_server_new();
        rtsp.gst_rtsp_server_set_address(server, "127.0.0.1");
        rtsp.gst_rtsp_server_set_service(server, port);
        Pointer factory = rtsp.gst_rtsp_media_factory_new();
        rtsp.gst_rtsp_media_factory_set_launch(factory, launch);
        rtsp.gst_rtsp_media_factory_set_shared(factory, false);
        if (args.length >= 5) {
            Pointer auth = rtsp.gst_rtsp_auth_new();
            Pointer token = rtsp.gst_rtsp_token_new("media.factory.role", G_TYPE_STRING, "user", null);
            rtsp.gst_rtsp_auth_add_basic(auth, rtsp.gst_rtsp_auth_make_basic(args[3], args[4]), token);
            rtsp.gst_rtsp_server_set_auth(server, auth);
            rtsp.gst_rtsp_media_factory_add_role(factory, "user", "media.factory.access", G_TYPE_BOOLEAN, 1,
                    "media.factory.construct", G_TYPE_BOOLEAN, 1, null);
        }
        Pointer mounts = rtsp.gst_rtsp_server_get_mount_points(server);
        rtsp.gst_rtsp_mount_points_add_factory(mounts, mount.startsWith("/") ? mount : "/" + mount, factory);
        if (rtsp.gst_rtsp_server_attach(server, null) == 0) {
            System.out.println("FAILED to listen on 127.0.0.1:" + port);
            System.exit(1);
        }
        System.out.println("READY");
        System.out.flush();
        glib.g_main_loop_run(glib.g_main_loop_new(null, false));
    }
}

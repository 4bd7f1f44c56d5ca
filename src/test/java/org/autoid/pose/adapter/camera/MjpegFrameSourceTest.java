package org.autoid.pose.adapter.camera;

import org.autoid.pose.adapter.image.Jpeg;
import org.autoid.pose.core.geometry.Side;
import org.autoid.pose.core.sim.SceneRenderer;
import org.autoid.pose.core.sim.SceneSpec;
import org.autoid.pose.core.sim.SceneSuites;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Set;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

/** The MJPEG reader against a real HTTP server on loopback streaming rendered frames. */
class MjpegFrameSourceTest {
    static List<byte[]> jpegs = new ArrayList<>();
    MjpegTestServer server;
    MjpegFrameSource source;

    @BeforeAll
    static void render() throws Exception {
        for (int i = 0; i < 3; i++) {
            SceneSpec s = SceneSpec.builder().box(SceneSuites.paperBox()).resting(Side.TOP, 0.04 + 0.01 * i, 0.01, 20 * i).build();
            jpegs.add(Jpeg.encode(SceneRenderer.render(s).image(), 92));
        }
    }

    @AfterEach
    void tearDown() {
        if (source != null) source.close();
        if (server != null) server.close();
    }

    private MjpegFrameSource open() {
        return source = new MjpegFrameSource(server.uri(), Duration.ofSeconds(2), Duration.ofSeconds(2),
                Duration.ofMillis(20), Duration.ofMillis(200));
    }

    @Test
    void readsRenderedFramesWithAndWithoutContentLength() throws Exception {
        server = new MjpegTestServer(jpegs, 5);
        server.queue(new MjpegTestServer.Plan(-1, Set.of(), false));
        open();
        long last = 0;
        for (int i = 0; i < 6; i++) {
            Frame f = source.grab();
            assertThat(f.image().width).isEqualTo(320);
            assertThat(f.image().height).isEqualTo(240);
            assertThat(f.seq()).isGreaterThan(last);
            last = f.seq();
        }
        assertThat(server.connections()).isEqualTo(1);
        source.close();
        server.close();
        server = new MjpegTestServer(jpegs, 5);
        open();
        for (int i = 0; i < 4; i++) assertThat(source.grab().image().width).isEqualTo(320);
    }

    @Test
    void aCutStreamIsReportedThenReconnected() throws Exception {
        server = new MjpegTestServer(jpegs, 5);
        server.queue(new MjpegTestServer.Plan(3, Set.of(), true));
        open();
        List<Long> seqs = new ArrayList<>();
        for (int i = 0; i < 3; i++) seqs.add(source.grab().seq());
        assertThatThrownBy(source::grab).isInstanceOfSatisfying(FrameSourceException.class,
                e -> assertThat(e.kind()).isEqualTo(FrameSourceException.Kind.LOST)).hasMessageContaining("stream ended");
        for (int i = 0; i < 3; i++) seqs.add(source.grab().seq());
        assertThat(server.connections()).isEqualTo(2);
        assertThat(seqs).isSorted().doesNotHaveDuplicates();
    }

    @Test
    void aCorruptPartIsOneBadFrameAndTheStreamGoesOn() throws Exception {
        server = new MjpegTestServer(jpegs, 5);
        server.queue(new MjpegTestServer.Plan(-1, Set.of(2), true));
        open();
        Frame a = source.grab(), b = source.grab();
        assertThatThrownBy(source::grab).isInstanceOfSatisfying(FrameSourceException.class,
                e -> assertThat(e.kind()).isEqualTo(FrameSourceException.Kind.CORRUPT_FRAME)).hasMessageContaining("not a JPEG");
        Frame c = source.grab();
        assertThat(c.seq()).isEqualTo(b.seq() + 2).isGreaterThan(a.seq());
        assertThat(server.connections()).isEqualTo(1);
    }

    @Test
    void aCorruptPartWithoutContentLengthToo() throws Exception {
        server = new MjpegTestServer(jpegs, 5);
        server.queue(new MjpegTestServer.Plan(-1, Set.of(1), false));
        open();
        source.grab();
        assertThatThrownBy(source::grab).isInstanceOf(FrameSourceException.class);
        assertThat(source.grab().image().width).isEqualTo(320);
        assertThat(server.connections()).isEqualTo(1);
    }

    @Test
    void noServerAndNotAStreamAreLostWithAClearMessage() throws Exception {
        server = new MjpegTestServer(jpegs, 5);
        source = new MjpegFrameSource(server.uri("/notmjpeg"), Duration.ofSeconds(1), Duration.ofSeconds(1),
                Duration.ofMillis(10), Duration.ofMillis(50));
        assertThatThrownBy(source::grab).isInstanceOfSatisfying(FrameSourceException.class,
                e -> assertThat(e.kind()).isEqualTo(FrameSourceException.Kind.LOST)).hasMessageContaining("not an MJPEG stream");
        source.close();
        int port = org.autoid.pose.testing.Tools.freeTcpPort();
        source = new MjpegFrameSource(java.net.URI.create("http://127.0.0.1:" + port + "/x"), Duration.ofSeconds(1),
                Duration.ofSeconds(1), Duration.ofMillis(10), Duration.ofMillis(50));
        assertThatThrownBy(source::grab).isInstanceOf(FrameSourceException.class).hasMessageContaining("cannot connect");
    }

    @Test
    void closeUnblocksAGrab() throws Exception {
        server = new MjpegTestServer(jpegs, 60_000); // one part, then silence
        open();
        source.grab();
        Thread t = new Thread(() -> {
            try {
                Thread.sleep(200);
            } catch (InterruptedException ignored) {
                // test ends
            }
            source.close();
        });
        t.start();
        long t0 = System.nanoTime();
        assertThatThrownBy(source::grab).isInstanceOfSatisfying(FrameSourceException.class,
                e -> assertThat(e.kind()).isEqualTo(FrameSourceException.Kind.CLOSED));
        assertThat((System.nanoTime() - t0) / 1e6).isLessThan(1500);
    }

    @Test
    void boundaryParsing() {
        assertThat(MjpegFrameSource.boundaryOf("multipart/x-mixed-replace; boundary=--myboundary")).isEqualTo("--myboundary");
        assertThat(MjpegFrameSource.boundaryOf("multipart/x-mixed-replace;boundary=\"b\"")).isEqualTo("b");
        assertThat(MjpegFrameSource.boundaryOf("image/jpeg")).isNull();
        assertThat(MjpegFrameSource.boundaryOf(null)).isNull();
    }
}

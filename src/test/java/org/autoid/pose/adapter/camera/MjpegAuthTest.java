package org.autoid.pose.adapter.camera;

import com.sun.net.httpserver.BasicAuthenticator;
import com.sun.net.httpserver.HttpExchange;
import com.sun.net.httpserver.HttpServer;
import com.sun.net.httpserver.HttpsConfigurator;
import com.sun.net.httpserver.HttpsServer;
import org.autoid.pose.adapter.image.Jpeg;
import org.autoid.pose.core.geometry.Side;
import org.autoid.pose.core.sim.SceneRenderer;
import org.autoid.pose.core.sim.SceneSpec;
import org.autoid.pose.core.sim.SceneSuites;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import javax.net.ssl.KeyManagerFactory;
import javax.net.ssl.SSLContext;
import javax.net.ssl.TrustManagerFactory;
import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.net.URI;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.security.KeyStore;
import java.security.MessageDigest;
import java.time.Duration;
import java.util.HashMap;
import java.util.HexFormat;
import java.util.List;
import java.util.Map;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

/**
 * The MJPEG source against real servers on loopback that do what IP cameras do: ask for Basic, ask for
 * Digest, redirect to HTTPS with a self-signed certificate (made here with the JDK's keytool and trusted
 * by the test's SSLContext only).
 */
class MjpegAuthTest {
    static final String USER = "operator", PASSWORD = "s3cret-Pw";
    static byte[] jpeg;
    @TempDir
    static Path dir;
    static SSLContext serverTls, clientTls;

    HttpServer http;
    HttpsServer https;
    final ExecutorService pool = Executors.newCachedThreadPool(r -> {
        Thread t = new Thread(r, "mjpeg-auth-server");
        t.setDaemon(true);
        return t;
    });
    final AtomicInteger requests = new AtomicInteger();
    final List<String> authorizations = new java.util.concurrent.CopyOnWriteArrayList<>();
    MjpegFrameSource source;

    @BeforeAll
    static void setUp() throws Exception {
        SceneSpec s = SceneSpec.builder().box(SceneSuites.paperBox()).resting(Side.TOP, 0.04, 0.01, 20).build();
        jpeg = Jpeg.encode(SceneRenderer.render(s).image(), 90);
        Path ks = dir.resolve("camera.p12");
        Path keytool = Path.of(System.getProperty("java.home"), "bin", "keytool");
        Process p = new ProcessBuilder(keytool.toString(), "-genkeypair", "-alias", "camera", "-keyalg", "RSA", "-keysize", "2048",
                "-dname", "CN=127.0.0.1", "-ext", "SAN=ip:127.0.0.1", "-validity", "2", "-storetype", "PKCS12",
                "-keystore", ks.toString(), "-storepass", "changeit", "-keypass", "changeit").redirectErrorStream(true).start();
        String out = new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8);
        assertThat(p.waitFor(60, TimeUnit.SECONDS)).isTrue();
        assertThat(p.exitValue()).as("keytool: " + out).isZero();
        KeyStore store = KeyStore.getInstance("PKCS12");
        try (InputStream in = Files.newInputStream(ks)) {
            store.load(in, "changeit".toCharArray());
        }
        KeyManagerFactory kmf = KeyManagerFactory.getInstance(KeyManagerFactory.getDefaultAlgorithm());
        kmf.init(store, "changeit".toCharArray());
        serverTls = SSLContext.getInstance("TLS");
        serverTls.init(kmf.getKeyManagers(), null, null);
        TrustManagerFactory tmf = TrustManagerFactory.getInstance(TrustManagerFactory.getDefaultAlgorithm());
        tmf.init(store);
        clientTls = SSLContext.getInstance("TLS");
        clientTls.init(null, tmf.getTrustManagers(), null);
    }

    @AfterEach
    void tearDown() {
        if (source != null) source.close();
        if (http != null) http.stop(0);
        if (https != null) https.stop(0);
        pool.shutdownNow();
    }

    /** Streams the JPEG as multipart until the client goes away. */
    private void stream(HttpExchange x) throws IOException {
        x.getResponseHeaders().set("Content-Type", "multipart/x-mixed-replace; boundary=cam");
        x.sendResponseHeaders(200, 0);
        try (OutputStream o = x.getResponseBody()) {
            for (int i = 0; i < 10_000; i++) {
                o.write(("--cam\r\nContent-Type: image/jpeg\r\nContent-Length: " + jpeg.length + "\r\n\r\n").getBytes(StandardCharsets.US_ASCII));
                o.write(jpeg);
                o.write("\r\n".getBytes(StandardCharsets.US_ASCII));
                o.flush();
                Thread.sleep(20);
            }
        } catch (IOException | InterruptedException gone) {
            // client closed
        }
    }

    private void startHttp() throws IOException {
        http = HttpServer.create(new InetSocketAddress(InetAddress.getLoopbackAddress(), 0), 0);
        http.setExecutor(pool);
        http.createContext("/basic", this::stream).setAuthenticator(new BasicAuthenticator("camera") {
            @Override
            public boolean checkCredentials(String u, String p) {
                return u.equals(USER) && p.equals(PASSWORD);
            }
        });
        http.createContext("/digest", x -> digest(x));
        http.createContext("/bearer", x -> {
            count(x);
            x.getResponseHeaders().add("WWW-Authenticate", "Bearer realm=\"camera\"");
            x.sendResponseHeaders(401, -1);
            x.close();
        });
        http.start();
    }

    private URI httpUri(String path) {
        return URI.create("http://127.0.0.1:" + http.getAddress().getPort() + path);
    }

    private void count(HttpExchange x) {
        requests.incrementAndGet();
        String a = x.getRequestHeaders().getFirst("Authorization");
        if (a != null) authorizations.add(a);
    }

    /** RFC 7616 Digest, MD5, qop=auth, checked here independently of the client's code. */
    private void digest(HttpExchange x) throws IOException {
        count(x);
        String nonce = "dcd98b7102dd2f0e8b11d0f600bfb0c093", realm = "IP Camera", opaque = "5ccc069c403ebaf9f0171e9517f40e41";
        String a = x.getRequestHeaders().getFirst("Authorization");
        if (a != null && a.startsWith("Digest ")) {
            Map<String, String> p = new HashMap<>();
            Matcher m = Pattern.compile("(\\w+)=(?:\"([^\"]*)\"|([^,\\s]+))").matcher(a.substring(7));
            while (m.find()) p.put(m.group(1), m.group(2) != null ? m.group(2) : m.group(3));
            String ha1 = md5(p.get("username") + ":" + realm + ":" + PASSWORD);
            String ha2 = md5("GET:" + x.getRequestURI().toString());
            String expected = md5(ha1 + ":" + nonce + ":" + p.get("nc") + ":" + p.get("cnonce") + ":auth:" + ha2);
            if (USER.equals(p.get("username")) && expected.equals(p.get("response")) && nonce.equals(p.get("nonce"))
                    && opaque.equals(p.get("opaque")) && x.getRequestURI().toString().equals(p.get("uri"))) {
                stream(x);
                return;
            }
        }
        x.getResponseHeaders().add("WWW-Authenticate", "Basic realm=\"" + realm + "\"");
        x.getResponseHeaders().add("WWW-Authenticate", "Digest realm=\"" + realm + "\", qop=\"auth,auth-int\", algorithm=MD5, nonce=\""
                + nonce + "\", opaque=\"" + opaque + "\"");
        x.sendResponseHeaders(401, -1);
        x.close();
    }

    private static String md5(String s) {
        try {
            return HexFormat.of().formatHex(MessageDigest.getInstance("MD5").digest(s.getBytes(StandardCharsets.UTF_8)));
        } catch (Exception e) {
            throw new IllegalStateException(e);
        }
    }

    private MjpegFrameSource open(URI uri, CameraCredentials c) {
        return source = new MjpegFrameSource(uri, c, clientTls, Duration.ofSeconds(3), Duration.ofSeconds(3),
                Duration.ofMillis(20), Duration.ofMillis(200));
    }

    private void assertStreams() throws Exception {
        long last = 0;
        for (int i = 0; i < 3; i++) {
            Frame f = source.grab();
            assertThat(f.image().width).isEqualTo(320);
            assertThat(f.seq()).isGreaterThan(last);
            last = f.seq();
        }
    }

    @Test
    void basicWithCredentialsFromTheUrlWhichAreNeverShown() throws Exception {
        startHttp();
        URI u = URI.create("http://" + USER + ":" + PASSWORD + "@127.0.0.1:" + http.getAddress().getPort() + "/basic");
        source = new MjpegFrameSource(u, CameraCredentials.resolve(u, null, Map.of()), null, Duration.ofSeconds(3),
                Duration.ofSeconds(3), Duration.ofMillis(20), Duration.ofMillis(200));
        assertThat(source.describe()).doesNotContain(PASSWORD).doesNotContain(USER + ":").contains("/basic");
        assertStreams();
    }

    @Test
    void digestIsPreferredOverBasic() throws Exception {
        startHttp();
        open(httpUri("/digest"), new CameraCredentials(USER, PASSWORD));
        assertStreams();
        assertThat(requests.get()).isEqualTo(2); // the challenge, then the answer
        assertThat(authorizations).hasSize(1).allMatch(a -> a.startsWith("Digest ") && !a.contains(PASSWORD));
    }

    @Test
    void aRedirectToHttpsWithASelfSignedCertificateTheTestTrusts() throws Exception {
        startHttp();
        https = HttpsServer.create(new InetSocketAddress(InetAddress.getLoopbackAddress(), 0), 0);
        https.setHttpsConfigurator(new HttpsConfigurator(serverTls));
        https.setExecutor(pool);
        https.createContext("/digest", x -> digest(x));
        https.start();
        String target = "https://127.0.0.1:" + https.getAddress().getPort() + "/digest";
        http.createContext("/old", x -> {
            x.getResponseHeaders().set("Location", target);
            x.sendResponseHeaders(301, -1);
            x.close();
        });
        open(httpUri("/old"), new CameraCredentials(USER, PASSWORD));
        assertStreams();
        assertThat(authorizations).hasSize(1).allMatch(a -> a.startsWith("Digest "));

        // Without the test's trust, the same certificate is refused (LOST, retried), never silently accepted.
        source.close();
        source = new MjpegFrameSource(URI.create(target), new CameraCredentials(USER, PASSWORD), null, Duration.ofSeconds(3),
                Duration.ofSeconds(3), Duration.ofMillis(20), Duration.ofMillis(200));
        assertThatThrownBy(source::grab).isInstanceOfSatisfying(FrameSourceException.class,
                e -> assertThat(e.kind()).isEqualTo(FrameSourceException.Kind.LOST)).hasMessageContaining("cannot connect");
    }

    @Test
    void aWrongPasswordIsOneClearErrorAndNoRetryStorm() throws Exception {
        startHttp();
        open(httpUri("/digest"), new CameraCredentials(USER, "wrong"));
        assertThatThrownBy(source::grab).isInstanceOfSatisfying(FrameSourceException.class,
                        e -> assertThat(e.kind()).isEqualTo(FrameSourceException.Kind.UNAVAILABLE))
                .hasMessageContaining("wrong user name or password").hasMessageContaining(USER).hasMessageNotContaining("wrong\"");
        assertThat(requests.get()).isEqualTo(2);
    }

    @Test
    void noCredentialsOrAnUnknownSchemeSayWhatToDo() throws Exception {
        startHttp();
        open(httpUri("/digest"), null);
        assertThatThrownBy(source::grab).isInstanceOfSatisfying(FrameSourceException.class,
                        e -> assertThat(e.kind()).isEqualTo(FrameSourceException.Kind.UNAVAILABLE))
                .hasMessageContaining("asks for a user name and password").hasMessageContaining(CameraCredentials.ENV_USER);
        source.close();
        open(httpUri("/bearer"), new CameraCredentials(USER, PASSWORD));
        assertThatThrownBy(source::grab).hasMessageContaining("only Basic and Digest");
    }

    @Test
    void httpsToHttpRedirectIsRefused() throws Exception {
        startHttp();
        https = HttpsServer.create(new InetSocketAddress(InetAddress.getLoopbackAddress(), 0), 0);
        https.setHttpsConfigurator(new HttpsConfigurator(serverTls));
        https.setExecutor(pool);
        https.createContext("/down", x -> {
            x.getResponseHeaders().set("Location", httpUri("/basic").toString());
            x.sendResponseHeaders(302, -1);
            x.close();
        });
        https.start();
        open(URI.create("https://127.0.0.1:" + https.getAddress().getPort() + "/down"), new CameraCredentials(USER, PASSWORD));
        assertThatThrownBy(source::grab).isInstanceOfSatisfying(FrameSourceException.class,
                e -> assertThat(e.kind()).isEqualTo(FrameSourceException.Kind.UNAVAILABLE)).hasMessageContaining("refused");
    }
}

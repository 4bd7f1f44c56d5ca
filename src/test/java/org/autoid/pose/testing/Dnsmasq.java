package org.autoid.pose.testing;

import org.xbill.DNS.DClass;
import org.xbill.DNS.Message;
import org.xbill.DNS.Name;
import org.xbill.DNS.Record;
import org.xbill.DNS.SimpleResolver;
import org.xbill.DNS.Type;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.net.InetSocketAddress;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;

/**
 * A real dnsmasq on 127.0.0.1 serving the given NAPTR records (and nothing from upstream).
 * {@code --local=/ROOT/} makes unknown names under ROOT answer NXDOMAIN.
 */
public final class Dnsmasq implements AutoCloseable {
    private final Process process;
    private final int port;
    private final Path log;

    private Dnsmasq(Process process, int port, Path log) {
        this.process = process;
        this.port = port;
        this.log = log;
    }

    /**
     * @param naptr entries for {@code --naptr-record=name,order,pref,flags,service,regexp[,replacement]}
     *              (dnsmasq splits on commas, so a regexp may not contain one)
     */
    public static Dnsmasq start(String localDomain, int localTtl, List<String> naptr) throws Exception {
        Path exe = Tools.requireTool("dnsmasq");
        IOException last = null;
        for (int attempt = 0; attempt < 3; attempt++) {
            int port = Tools.freeUdpPort();
            List<String> cmd = new ArrayList<>(List.of(exe.toString(), "--no-daemon", "--port=" + port,
                    "--listen-address=127.0.0.1", "--bind-interfaces", "--no-resolv", "--no-hosts",
                    "--conf-file=/dev/null", "--pid-file=", "--local=/" + localDomain + "/", "--local-ttl=" + localTtl));
            naptr.forEach(r -> cmd.add("--naptr-record=" + r));
            Path log = Files.createTempFile("dnsmasq", ".log");
            Process p = new ProcessBuilder(cmd).redirectErrorStream(true).redirectOutput(log.toFile()).start();
            Dnsmasq d = new Dnsmasq(p, port, log);
            if (d.awaitReady(Duration.ofSeconds(5))) return d;
            d.close();
            last = new IOException("dnsmasq did not answer on port " + port + ": " + Files.readString(log));
        }
        throw new UncheckedIOException(last);
    }

    private boolean awaitReady(Duration max) throws Exception {
        long end = System.nanoTime() + max.toNanos();
        SimpleResolver r = new SimpleResolver(address());
        r.setTimeout(Duration.ofMillis(200));
        Message q = Message.newQuery(Record.newRecord(Name.fromString("ready.check."), Type.A, DClass.IN));
        while (System.nanoTime() < end) {
            if (!process.isAlive()) return false;
            try {
                r.send(q);
                return true;
            } catch (IOException notYet) {
                Thread.sleep(50);
            }
        }
        return false;
    }

    public InetSocketAddress address() { return new InetSocketAddress("127.0.0.1", port); }

    public int port() { return port; }

    @Override
    public void close() throws IOException {
        process.destroy();
        try {
            if (!process.waitFor(3, java.util.concurrent.TimeUnit.SECONDS)) process.destroyForcibly();
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            process.destroyForcibly();
        }
        Files.deleteIfExists(log);
    }
}

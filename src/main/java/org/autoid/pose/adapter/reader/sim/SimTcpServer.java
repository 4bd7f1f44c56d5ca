package org.autoid.pose.adapter.reader.sim;

import org.autoid.pose.adapter.reader.TcpLink;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

import java.io.IOException;
import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.net.ServerSocket;
import java.net.Socket;

/**
 * A simulated reader's TCP front end, like a network reader's BRI port (2189 on real readers) or
 * LLRP port (5084): every accepted socket is one more host connection.
 */
public final class SimTcpServer implements AutoCloseable {
    private static final Logger log = LoggerFactory.getLogger(SimTcpServer.class);

    private final ReaderSimulator<?> sim;
    private final ServerSocket server;
    private final Thread acceptor;

    SimTcpServer(ReaderSimulator<?> sim, InetAddress bind, int port) throws IOException {
        this.sim = sim;
        this.server = new ServerSocket();
        server.setReuseAddress(true);
        server.bind(new InetSocketAddress(bind, port));
        this.acceptor = new Thread(this::acceptLoop, sim.threadPrefix() + " tcp " + port());
        acceptor.setDaemon(true);
        acceptor.start();
        log.info("{} listening on {}:{}", sim.label(), bind.getHostAddress(), port());
    }

    /** The port actually bound (useful after asking for port 0). */
    public int port() {
        return server.getLocalPort();
    }

    private void acceptLoop() {
        while (!server.isClosed()) {
            try {
                Socket s = server.accept();
                sim.serve(new TcpLink(s));
            } catch (IOException e) {
                if (!server.isClosed()) log.warn("{} accept failed: {}", sim.label(), e.getMessage());
            }
        }
    }

    /** Stops listening; connections already made stay until the simulator closes them. */
    @Override
    public void close() {
        try {
            server.close();
        } catch (IOException ignored) {
            // closing anyway
        }
        try {
            acceptor.join(2000);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }
}

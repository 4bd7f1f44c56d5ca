package org.autoid.pose.adapter.reader;

import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.net.InetSocketAddress;
import java.net.Socket;
import java.net.SocketTimeoutException;

/** BRI over TCP; network Intermec readers listen on port 2189. */
public final class TcpLink implements BriLink {
    public static final int DEFAULT_PORT = 2189;
    static final int POLL_MS = 10;

    private final Socket socket;
    private final InputStream in;
    private final OutputStream out;
    private final String name;
    private volatile boolean closed;

    /** Wraps a connected socket (the simulator uses this for accepted connections). */
    public TcpLink(Socket socket) throws IOException {
        this.socket = socket;
        socket.setSoTimeout(POLL_MS);
        socket.setTcpNoDelay(true);
        this.in = socket.getInputStream();
        this.out = socket.getOutputStream();
        this.name = socket.getInetAddress().getHostAddress() + ":" + socket.getPort();
    }

    public static Opener opener(String host, int port, int connectTimeoutMs) {
        return () -> connect(host, port, connectTimeoutMs);
    }

    public static TcpLink connect(String host, int port, int connectTimeoutMs) throws IOException {
        Socket s = new Socket();
        try {
            s.connect(new InetSocketAddress(host, port), connectTimeoutMs);
            return new TcpLink(s);
        } catch (IOException e) {
            s.close();
            throw new IOException("cannot connect to reader at " + host + ":" + port + ": " + e.getMessage(), e);
        }
    }

    @Override
    public int read(byte[] buffer) throws IOException {
        if (closed) return -1;
        try {
            return in.read(buffer);
        } catch (SocketTimeoutException e) {
            return 0;
        }
    }

    @Override
    public void write(byte[] data) throws IOException {
        out.write(data);
        out.flush();
    }

    @Override
    public String describe() {
        return name;
    }

    @Override
    public void close() {
        closed = true;
        try {
            socket.close();
        } catch (IOException ignored) {
            // closing anyway
        }
    }
}

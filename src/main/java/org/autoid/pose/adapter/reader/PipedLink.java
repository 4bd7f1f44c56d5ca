package org.autoid.pose.adapter.reader;

import java.io.ByteArrayOutputStream;
import java.io.IOException;

/**
 * An in-memory full-duplex link: two ends, what one writes the other reads. Lets the GUI,
 * samples and tests wire the BRI simulator to a {@link BriReader} without a serial port or socket.
 */
public final class PipedLink implements BriLink {
    static final int POLL_MS = 10;

    private final Inbox inbox;
    private final Inbox peerInbox;
    private final String name;

    private PipedLink(Inbox inbox, Inbox peerInbox, String name) {
        this.inbox = inbox;
        this.peerInbox = peerInbox;
        this.name = name;
    }

    /** Two connected ends: {@code [0]} for the reader (driver), {@code [1]} for the device. */
    public static PipedLink[] pair(String name) {
        Inbox a = new Inbox(), b = new Inbox();
        return new PipedLink[]{new PipedLink(a, b, name + "/driver"), new PipedLink(b, a, name + "/device")};
    }

    @Override
    public int read(byte[] buffer) throws IOException {
        return inbox.take(buffer, POLL_MS);
    }

    @Override
    public void write(byte[] data) throws IOException {
        if (inbox.isClosed()) throw new IOException(name + " is closed");
        peerInbox.put(data);
    }

    @Override
    public String describe() {
        return name;
    }

    @Override
    public void close() {
        inbox.close();
        peerInbox.close();
    }

    private static final class Inbox {
        private final ByteArrayOutputStream bytes = new ByteArrayOutputStream();
        private boolean closed;

        synchronized void put(byte[] data) throws IOException {
            if (closed) throw new IOException("pipe closed");
            bytes.write(data, 0, data.length);
            notifyAll();
        }

        synchronized int take(byte[] buffer, int waitMs) throws IOException {
            long deadline = System.nanoTime() + waitMs * 1_000_000L;
            while (bytes.size() == 0 && !closed) {
                long left = (deadline - System.nanoTime()) / 1_000_000L;
                if (left <= 0) return 0;
                try {
                    wait(left);
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                    throw new IOException("interrupted");
                }
            }
            if (bytes.size() == 0) return -1;
            byte[] all = bytes.toByteArray();
            int n = Math.min(buffer.length, all.length);
            System.arraycopy(all, 0, buffer, 0, n);
            bytes.reset();
            bytes.write(all, n, all.length - n);
            return n;
        }

        synchronized boolean isClosed() {
            return closed;
        }

        synchronized void close() {
            closed = true;
            notifyAll();
        }
    }
}

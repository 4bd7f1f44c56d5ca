package org.autoid.pose.adapter.reader;

import org.slf4j.Logger;

import java.time.Duration;
import java.time.Instant;
import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;

/**
 * What a {@link TagReader} driver keeps about its link, whatever the protocol (BRI, LLRP): the
 * {@link ConnectionStatus} and its listeners, the tag listeners, and the reconnect schedule
 * (docs/reader.md "Connection state and reconnection"): after a failed attempt the next one waits
 * {@code backoffInitial}, doubling per failure up to {@code backoffMax}; calls inside that window
 * fail fast without I/O; after {@code maxAttempts} failures (0 = never) the state is
 * {@link ConnectionState#FAILED} until {@link #connectRequested()}.
 *
 * <p>The driver owns the link itself and calls in at each step. Not thread-safe on its own: the
 * driver calls it under its lock; {@link #status()} and the listener lists may be used from any thread.
 */
public final class ConnectionKeeper {
    private final Logger log;
    private final String what;
    private final String name;
    private final Duration backoffInitial;
    private final Duration backoffMax;
    private final int maxAttempts;
    private final List<TagListener> tagListeners = new CopyOnWriteArrayList<>();
    private final List<ConnectionListener> connectionListeners = new CopyOnWriteArrayList<>();

    private volatile ConnectionStatus status = new ConnectionStatus(ConnectionState.DISCONNECTED, "", Instant.now());
    private int failedAttempts;
    private long nextAttemptNanos;
    private String lastError = "";

    /**
     * @param log  the driver's logger (the log lines keep the driver's name)
     * @param what how log lines and messages name the reader, e.g. {@code "BRI reader"}
     * @param name the reader's address, as in messages
     */
    public ConnectionKeeper(Logger log, String what, String name, Duration backoffInitial, Duration backoffMax,
                            int maxAttempts) {
        this.log = log;
        this.what = what + " " + name;
        this.name = name;
        this.backoffInitial = backoffInitial;
        this.backoffMax = backoffMax;
        this.maxAttempts = maxAttempts;
    }

    public ConnectionStatus status() {
        return status;
    }

    public boolean isClosed() {
        return status.state() == ConnectionState.CLOSED;
    }

    /**
     * An explicit connect: throws when closed, else starts the schedule over (also out of
     * {@link ConnectionState#FAILED}); harmless while connected.
     */
    public void connectRequested() throws ReaderException {
        if (isClosed()) throw new ReaderException(name + " is closed", false);
        failedAttempts = 0;
        nextAttemptNanos = 0;
    }

    /** Before a lazy attempt (the link is down): throws when closed, failed or still inside the back-off. */
    public void checkAttemptAllowed() throws ReaderException {
        switch (status.state()) {
            case CLOSED -> throw new ReaderException(name + " is closed", false);
            case FAILED -> throw new ReaderException(name + " failed: " + lastError, true);
            default -> { }
        }
        long wait = nextAttemptNanos - System.nanoTime();
        if (wait > 0) {
            throw new ReaderException("not connected to " + name + ", next attempt in " + (wait / 1_000_000)
                    + " ms (last error: " + lastError + ")", true);
        }
    }

    /** The attempt succeeded; {@code reason} is the status reason (the reader's identity), may be empty. */
    public void connected(String reason) {
        failedAttempts = 0;
        lastError = "";
        log.info("connected to {}: {}", what, reason.isEmpty() ? "?" : reason);
        setStatus(ConnectionState.CONNECTED, reason);
    }

    /**
     * The attempt failed (the driver has closed what it opened): schedules the next one or gives up.
     *
     * @return what the driver throws
     */
    public ReaderException attemptFailed(Exception e) {
        failedAttempts++;
        lastError = e.getMessage();
        long backoff = backoffMillis(failedAttempts);
        nextAttemptNanos = System.nanoTime() + backoff * 1_000_000L;
        if (maxAttempts > 0 && failedAttempts >= maxAttempts) {
            log.error("giving up on {} after {} attempts: {}", what, failedAttempts, lastError);
            setStatus(ConnectionState.FAILED, lastError);
        } else {
            log.warn("connecting to {} failed (attempt {}, next in {} ms): {}", what, failedAttempts, backoff, lastError);
            setStatus(ConnectionState.RECONNECTING, "attempt " + failedAttempts + " failed: " + lastError);
        }
        return e instanceof ReaderException re ? re : new ReaderException(lastError, true, e);
    }

    /** A live link was lost (the driver has closed it): the first attempt waits {@code backoffInitial}. */
    public void linkLost(String reason) {
        failedAttempts = 0;
        lastError = reason;
        nextAttemptNanos = System.nanoTime() + backoffMillis(1) * 1_000_000L;
        log.warn("lost {}: {}; reconnecting", what, reason);
        setStatus(ConnectionState.RECONNECTING, reason);
    }

    /** The driver closed the reader for good. */
    public void closed() {
        setStatus(ConnectionState.CLOSED, "closed");
    }

    private long backoffMillis(int failures) {
        long ms = backoffInitial.toMillis();
        for (int i = 1; i < failures && ms < backoffMax.toMillis(); i++) ms *= 2;
        return Math.min(ms, backoffMax.toMillis());
    }

    public void addTagListener(TagListener l) {
        tagListeners.add(l);
    }

    public void removeTagListener(TagListener l) {
        tagListeners.remove(l);
    }

    public void addConnectionListener(ConnectionListener l) {
        connectionListeners.add(l);
    }

    public void removeConnectionListener(ConnectionListener l) {
        connectionListeners.remove(l);
    }

    /** Tells every tag listener; one that throws is logged and the others still hear of it. */
    public void tagSeen(TagRead read) {
        for (TagListener l : tagListeners) {
            try {
                l.onTag(read);
            } catch (RuntimeException e) {
                log.error("tag listener failed on {}", read, e);
            }
        }
    }

    private void setStatus(ConnectionState state, String reason) {
        ConnectionStatus s = new ConnectionStatus(state, reason, Instant.now());
        status = s;
        for (ConnectionListener l : connectionListeners) {
            try {
                l.onConnectionStatus(s);
            } catch (RuntimeException e) {
                log.error("connection listener failed on {}", s, e);
            }
        }
    }
}

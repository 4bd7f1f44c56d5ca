package org.autoid.pose.adapter.reader.sim;

import org.autoid.pose.adapter.reader.BriLink;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

import java.io.IOException;
import java.util.Optional;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;

/**
 * One host connected to a simulated reader over any {@link BriLink} (pty, TCP socket,
 * in-process pipe): the thread that serves it until either side ends it, and the shared
 * {@link FaultPlan} applied to each message sent. What is said on the link is the protocol's:
 * BRI ({@link SimConnection}) or LLRP ({@code sim.llrp.LlrpSimConnection}).
 */
public abstract class HostConnection implements AutoCloseable {
    /** The subclass's logger, so log lines keep naming the protocol's connection class. */
    protected final Logger log = LoggerFactory.getLogger(getClass());
    protected final BriLink link;
    private final ReaderSimulator<?> sim;
    private final CountDownLatch closed = new CountDownLatch(1);
    private final Thread thread;
    private volatile boolean running = true;

    protected HostConnection(ReaderSimulator<?> sim, BriLink link) {
        this.sim = sim;
        this.link = link;
        this.thread = new Thread(this::run, sim.threadPrefix() + " " + link.describe());
        thread.setDaemon(true);
    }

    void start() {
        thread.start();
    }

    public String describe() {
        return link.describe();
    }

    /** Waits until the connection has ended; false on timeout. */
    public boolean awaitClosed(long timeout, TimeUnit unit) throws InterruptedException {
        return closed.await(timeout, unit);
    }

    public boolean isOpen() {
        return closed.getCount() > 0;
    }

    @Override
    public void close() {
        running = false;
        link.close();
        if (Thread.currentThread() != thread) {
            thread.interrupt();
            try {
                thread.join(2000);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            }
        }
    }

    /**
     * The conversation with the host: returns when the host is gone or {@link #running()} turns
     * false; an {@link IOException} ends the connection too.
     */
    protected abstract void serve() throws IOException, InterruptedException;

    /** False once the connection is ending (closed, a {@code DISCONNECT} fault, the host said goodbye). */
    protected final boolean running() {
        return running;
    }

    /** Ends the connection from the simulator's side. */
    protected final void hangUp() {
        running = false;
        link.close();
    }

    /**
     * The shared fault plan's verdict on the next message sent ({@code what} names it in the log):
     * waits the reply delay, then gives the fault, if any. {@code SILENCE} while the reader is
     * silent (no reply counted), or {@code DISCONNECT} (the connection is already hung up): send nothing.
     */
    protected final Optional<SimFault> nextFault(String what) throws InterruptedException {
        FaultPlan faults = sim.faults();
        if (faults.silent()) {
            log.debug("{}: silent, not sending {}", sim.label(), what);
            return Optional.of(SimFault.SILENCE);
        }
        Optional<SimFault> fault = faults.next();
        long delay = faults.replyDelayMs() + (fault.orElse(null) == SimFault.DELAY ? faults.delayMs() : 0);
        if (delay > 0) Thread.sleep(delay);
        if (fault.isPresent()) log.info("{}: {} on {}", sim.label(), fault.get(), what);
        if (fault.orElse(null) == SimFault.DISCONNECT) hangUp();
        return fault;
    }

    private void run() {
        log.info("{}: host connected on {}", sim.label(), link.describe());
        try {
            serve();
        } catch (IOException e) {
            if (running) log.info("{}: connection {} ended: {}", sim.label(), link.describe(), e.getMessage());
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        } finally {
            running = false;
            link.close();
            sim.connectionEnded(this);
            closed.countDown();
            log.info("{}: host on {} disconnected", sim.label(), link.describe());
        }
    }
}

package org.autoid.pose.adapter.reader.sim;

import org.autoid.pose.adapter.reader.BriLink;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import java.util.Random;
import java.util.concurrent.ConcurrentLinkedQueue;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;

/**
 * One host connected to the simulator, over any {@link BriLink} (pty, TCP socket, in-process
 * pipe): a thread that frames commands, runs them through its own
 * {@link BriCommandInterpreter} (attributes are per connection), applies the
 * {@link FaultPlan}, and sends replies and asynchronous {@code EVT:} lines.
 */
public final class SimConnection implements AutoCloseable {
    private static final Logger log = LoggerFactory.getLogger(SimConnection.class);

    private final BriSimulator sim;
    private final BriLink link;
    private final BriCommandInterpreter interpreter;
    private final BriCommandFramer framer = new BriCommandFramer();
    private final ConcurrentLinkedQueue<String> pendingEvents = new ConcurrentLinkedQueue<>();
    private final Random random = new Random();
    private final CountDownLatch closed = new CountDownLatch(1);
    private final Thread thread;
    private volatile boolean running = true;

    SimConnection(BriSimulator sim, BriLink link) {
        this.sim = sim;
        this.link = link;
        this.interpreter = new BriCommandInterpreter(sim.field(), sim.version());
        this.thread = new Thread(this::run, "bri-sim " + link.describe());
        thread.setDaemon(true);
    }

    void start() {
        thread.start();
    }

    public String describe() {
        return link.describe();
    }

    void queueEvent(String line) {
        pendingEvents.add(line);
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

    private void run() {
        byte[] buffer = new byte[512];
        log.info("simulator: host connected on {}", link.describe());
        try {
            while (running) {
                int n = link.read(buffer);
                if (n < 0) break;
                if (n > 0) {
                    List<String> commands = new ArrayList<>();
                    framer.feed(buffer, 0, n, interpreter.tty(), commands::add);
                    for (String c : commands) {
                        if (!running) break;
                        answer(c);
                    }
                }
                if (running) sendEvents();
            }
        } catch (IOException e) {
            if (running) log.info("simulator: connection {} ended: {}", link.describe(), e.getMessage());
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        } finally {
            running = false;
            link.close();
            sim.connectionEnded(this);
            closed.countDown();
            log.info("simulator: host on {} disconnected", link.describe());
        }
    }

    private void answer(String command) throws IOException, InterruptedException {
        List<String> reply = interpreter.execute(command, sim.nowMs());
        FaultPlan faults = sim.faults();
        if (faults.silent()) {
            log.debug("simulator: silent, ignoring '{}'", command);
            return;
        }
        Optional<SimFault> fault = faults.next();
        long delay = faults.replyDelayMs() + (fault.orElse(null) == SimFault.DELAY ? faults.delayMs() : 0);
        if (delay > 0) Thread.sleep(delay);
        if (fault.isPresent()) log.info("simulator: {} on the reply to '{}'", fault.get(), command);
        else log.debug("simulator: '{}' -> {}", command, reply);
        if (fault.orElse(null) == SimFault.DISCONNECT) {
            running = false;
            link.close();
            return;
        }
        byte[] bytes = FaultRenderer.render(reply, fault.orElse(null), random, eventLine());
        if (bytes.length > 0) link.write(bytes);
    }

    private String eventLine() {
        List<SimTag> tags = sim.field().all();
        return "EVT:TAG H" + (tags.isEmpty() ? "300000000000000000000001" : tags.get(0).epcHex());
    }

    private void sendEvents() throws IOException {
        List<String> lines = new ArrayList<>(interpreter.tick(sim.nowMs()));
        for (String e; (e = pendingEvents.poll()) != null; ) lines.add(e);
        if (lines.isEmpty() || sim.faults().silent()) return;
        StringBuilder sb = new StringBuilder();
        for (String l : lines) sb.append(l).append("\r\n");
        link.write(sb.toString().getBytes(StandardCharsets.US_ASCII));
    }
}

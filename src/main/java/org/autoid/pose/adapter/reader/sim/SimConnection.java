package org.autoid.pose.adapter.reader.sim;

import org.autoid.pose.adapter.reader.BriLink;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import java.util.concurrent.ConcurrentLinkedQueue;

/**
 * One host connected to the BRI simulator: frames commands, runs them through its own
 * {@link BriCommandInterpreter} (attributes are per connection), applies the
 * {@link FaultPlan}, and sends replies and asynchronous {@code EVT:} lines.
 */
public final class SimConnection extends HostConnection {
    private final BriSimulator sim;
    private final BriCommandInterpreter interpreter;
    private final BriCommandFramer framer = new BriCommandFramer();
    private final ConcurrentLinkedQueue<String> pendingEvents = new ConcurrentLinkedQueue<>();
    private final Random random = new Random();

    SimConnection(BriSimulator sim, BriLink link) {
        super(sim, link);
        this.sim = sim;
        this.interpreter = new BriCommandInterpreter(sim.field(), sim.version());
    }

    void queueEvent(String line) {
        pendingEvents.add(line);
    }

    @Override
    protected void serve() throws IOException, InterruptedException {
        byte[] buffer = new byte[512];
        while (running()) {
            int n = link.read(buffer);
            if (n < 0) break;
            if (n > 0) {
                List<String> commands = new ArrayList<>();
                framer.feed(buffer, 0, n, interpreter.tty(), commands::add);
                for (String c : commands) {
                    if (!running()) break;
                    answer(c);
                }
            }
            if (running()) sendEvents();
        }
    }

    private void answer(String command) throws IOException, InterruptedException {
        List<String> reply = interpreter.execute(command, sim.nowMs());
        SimFault fault = nextFault("the reply to '" + command + "'").orElse(null);
        if (fault == null) log.debug("simulator: '{}' -> {}", command, reply);
        if (fault == SimFault.SILENCE || fault == SimFault.DISCONNECT) return;
        byte[] bytes = FaultRenderer.render(reply, fault, random, eventLine());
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

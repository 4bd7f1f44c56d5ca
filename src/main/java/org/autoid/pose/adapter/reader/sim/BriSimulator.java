package org.autoid.pose.adapter.reader.sim;

import org.autoid.pose.adapter.reader.BriLink;
import org.autoid.pose.adapter.reader.BriReader;
import org.autoid.pose.adapter.reader.BriReaderConfig;
import org.autoid.pose.adapter.reader.SerialLink;

import java.io.IOException;
import java.util.List;

/**
 * A simulated Intermec BRI reader: a field of tags (scripted or changed live), a fault plan,
 * and any number of host connections over a pty, TCP, or an in-process pipe. Each connection
 * has its own attributes, as on a real reader; the field and faults are shared.
 *
 * <pre>
 * BriSimulator sim = new BriSimulator();
 * sim.setTags(List.of(SimTag.of("3005FB63AC1F3681EC880468")));
 * BriReader reader = sim.newInProcessReader(BriReaderConfig.defaults());
 * </pre>
 */
public final class BriSimulator extends ReaderSimulator<SimConnection> {
    private final List<String> version;

    public BriSimulator() {
        this(BriCommandInterpreter.DEFAULT_VERSION);
    }

    public BriSimulator(List<String> version) {
        super(new TagField(), "bri-sim", "simulator");
        this.version = List.copyOf(version);
    }

    @Override
    protected SimConnection newConnection(BriLink link) {
        return new SimConnection(this, link);
    }

    List<String> version() {
        return version;
    }

    /** Sends an asynchronous line (e.g. {@code EVT:TRIGGER dock GPIO 1}) to every connected host. */
    public void emitEvent(String line) {
        for (SimConnection c : connections()) c.queueEvent(line);
    }

    /** Opens the simulator's end of a serial line (e.g. one end of a socat pty pair) and serves it. */
    public SimConnection serveSerial(String portName) throws IOException {
        return serve(SerialLink.open(portName, SerialLink.DEFAULT_BAUD));
    }

    /** A reader wired to this simulator in process (no serial port, no socket); reconnects make new pipes. */
    public BriReader newInProcessReader(BriReaderConfig config) {
        return new BriReader(this::connectInProcess, config, "in-process simulator");
    }
}

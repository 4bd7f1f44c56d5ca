package org.autoid.pose.app.cli;

import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ObjectNode;
import org.autoid.pose.adapter.reader.BriReaderConfig;
import org.autoid.pose.adapter.reader.ConnectionStatus;
import org.autoid.pose.adapter.reader.TagPoller;
import org.autoid.pose.adapter.reader.TagRead;
import org.autoid.pose.adapter.reader.TagReader;
import org.autoid.pose.app.cli.options.ExitCodes;
import org.autoid.pose.app.cli.options.ReaderOptions;
import org.autoid.pose.app.cli.options.StopOptions;
import org.autoid.pose.app.cli.options.UsageErrors;
import org.autoid.pose.station.Owned;
import org.autoid.pose.station.SimulatedStation;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;

import java.io.PrintWriter;
import java.time.Duration;
import java.util.List;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.atomic.AtomicInteger;

/**
 * {@code pose reader}: polls an Intermec BRI reader and prints arrivals and departures of EPCs
 * as JSON lines, until killed (or {@code --count} events / {@code --duration}).
 */
@Command(name = "reader", mixinStandardHelpOptions = true,
        description = {"Poll an Intermec BRI reader; print EPC arrivals/departures as JSON lines.",
                "Example: pose reader --port /dev/ttyUSB0   |   pose reader --tcp 192.168.1.50:2189"})
public final class ReaderCommand implements java.util.concurrent.Callable<Integer> {

    @Mixin ReaderOptions readerOptions;

    @Option(names = "--misses", defaultValue = "3",
            description = "Missed reads before a tag counts as departed (default ${DEFAULT-VALUE}).")
    int misses;

    @Option(names = "--antennas", split = ",", defaultValue = "1", description = "Antennas to read (ATTRIB ANTS), e.g. 1,2.")
    List<Integer> antennas;

    @Option(names = "--timeout", paramLabel = "MS", defaultValue = "1000", description = "Reply timeout in ms (default ${DEFAULT-VALUE}).")
    long timeoutMs;

    @Option(names = "--events", description = "Also turn on the reader's EVT:TAG reports (READ ... REPORT=EVENT).")
    boolean eventReports;

    @Option(names = "--status", description = "Also print connection state changes as JSON lines.")
    boolean status;

    @Mixin StopOptions stop;

    @Spec
    CommandSpec spec;

    private final ObjectMapper json = new ObjectMapper();
    /** What opening the reader opened besides (the simulator behind {@code --reader sim}). */
    private final Owned owned = new Owned();

    @Override
    public Integer call() throws Exception {
        PrintWriter out = spec.commandLine().getOut();
        if (!readerOptions.given()) throw UsageErrors.of(spec, "give the reader: --port PORT (serial) or --tcp HOST[:PORT]");
        if (misses < 1) throw UsageErrors.of(spec, "--misses must be >= 1, was " + misses);
        if (timeoutMs <= 0) throw UsageErrors.of(spec, "--timeout must be positive, was " + timeoutMs);
        BriReaderConfig config = BriReaderConfig.defaults().withAntennas(antennas)
                .withReplyTimeout(Duration.ofMillis(timeoutMs)).withEventReports(eventReports);
        TagReader reader;
        try {
            reader = readerOptions.choice(config, SimulatedStation.SAMPLE_EPC_HEX).open(owned);
        } catch (IllegalArgumentException e) {
            owned.close();
            throw UsageErrors.of(spec, e.getMessage());
        }
        Integer count = stop.count();
        CountDownLatch done = new CountDownLatch(count == null ? Integer.MAX_VALUE : count);
        AtomicInteger printed = new AtomicInteger();
        if (status) reader.addConnectionListener(s -> print(out, statusLine(s)));
        TagPoller poller = new TagPoller(reader, readerOptions.period(), misses, new TagPoller.Listener() {
            @Override
            public void onArrival(TagRead tag) {
                emit(tag, "arrival");
            }

            @Override
            public void onDeparture(TagRead lastSeen) {
                emit(lastSeen, "departure");
            }

            private void emit(TagRead tag, String event) {
                if (count != null && printed.get() >= count) return;
                printed.incrementAndGet();
                print(out, tagLine(event, tag));
                done.countDown();
            }
        });
        try (ShutdownHook h = ShutdownHook.install("reader-shutdown", () -> {
            poller.stop();
            reader.close();
        })) {
            poller.start();
            stop.await(done);
        } finally {
            poller.stop();
            reader.close();
            owned.close();
        }
        return count != null && printed.get() < count ? ExitCodes.SOME_FAILED : ExitCodes.OK;
    }

    private ObjectNode tagLine(String event, TagRead tag) {
        ObjectNode n = json.createObjectNode();
        n.put("event", event);
        n.put("epc", tag.epcHex());
        n.put("antenna", tag.antenna());
        n.put("time", tag.time().toString());
        return n;
    }

    private ObjectNode statusLine(ConnectionStatus s) {
        ObjectNode n = json.createObjectNode();
        n.put("event", "status");
        n.put("state", s.state().name());
        n.put("reason", s.reason());
        n.put("time", s.since().toString());
        return n;
    }

    private synchronized void print(PrintWriter out, ObjectNode node) {
        try {
            out.println(json.writeValueAsString(node));
        } catch (com.fasterxml.jackson.core.JsonProcessingException e) {
            throw new IllegalStateException(e);
        }
        out.flush();
    }
}

package org.autoid.pose.app.cli;

import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ObjectNode;
import org.autoid.pose.adapter.reader.BriReader;
import org.autoid.pose.adapter.reader.BriReaderConfig;
import org.autoid.pose.adapter.reader.ConnectionStatus;
import org.autoid.pose.adapter.reader.TagPoller;
import org.autoid.pose.adapter.reader.TagRead;
import org.autoid.pose.adapter.reader.TagReader;
import org.autoid.pose.adapter.reader.llrp.LlrpReader;
import org.autoid.pose.adapter.reader.llrp.LlrpReaderConfig;
import picocli.CommandLine.ArgGroup;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;

import java.io.PrintWriter;
import java.time.Duration;
import java.util.List;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicInteger;

/**
 * {@code pose reader}: polls an Intermec BRI reader or an LLRP reader and prints arrivals and
 * departures of EPCs as JSON lines, until killed (or {@code --count} events / {@code --duration}).
 */
@Command(name = "reader", mixinStandardHelpOptions = true,
        description = {"Poll an Intermec BRI reader or an LLRP reader; print EPC arrivals/departures as JSON lines.",
                "Example: pose reader --port /dev/ttyUSB0   |   pose reader --tcp 192.168.1.50:2189",
                "         pose reader --llrp 192.168.1.60 --antennas 1,2   (Impinj, Zebra: LLRP on port 5084)"})
public final class ReaderCommand implements java.util.concurrent.Callable<Integer> {

    static final class Target {
        @Option(names = "--port", paramLabel = "PORT", description = "Serial port (e.g. /dev/ttyUSB0, COM3).")
        String port;

        @Option(names = "--tcp", paramLabel = "HOST[:PORT]", description = "Network reader (BRI port 2189 by default).")
        String tcp;

        @Option(names = "--llrp", paramLabel = "HOST[:PORT]", description = "LLRP reader (Impinj, Zebra, ...; port 5084 by default).")
        String llrp;
    }

    @ArgGroup(exclusive = true, multiplicity = "1")
    Target target;

    @Option(names = "--baud", defaultValue = "115200", description = "Serial speed (default ${DEFAULT-VALUE}; 8N1).")
    int baud;

    @Option(names = "--period", paramLabel = "MS", defaultValue = "250", description = "Read period in ms (default ${DEFAULT-VALUE}).")
    long periodMs;

    @Option(names = "--misses", defaultValue = "3",
            description = "Missed reads before a tag counts as departed (default ${DEFAULT-VALUE}).")
    int misses;

    @Option(names = "--antennas", split = ",", defaultValue = "1", description = "Antennas to read (BRI ATTRIB ANTS, LLRP AntennaIDs), e.g. 1,2.")
    List<Integer> antennas;

    @Option(names = "--timeout", paramLabel = "MS", defaultValue = "1000",
            description = "Reply timeout in ms (default ${DEFAULT-VALUE}; LLRP: 5000, a factory reset takes a reader a while).")
    long timeoutMs;

    @Option(names = "--events", description = "Also turn on the reader's EVT:TAG reports (READ ... REPORT=EVENT).")
    boolean eventReports;

    @Option(names = "--llrp-mode", paramLabel = "continuous|periodic", defaultValue = "continuous",
            description = "LLRP ROSpec: continuous (default; a report per tag read) or periodic (one round per --period).")
    String llrpMode;

    @Option(names = "--status", description = "Also print connection state changes as JSON lines.")
    boolean status;

    @Option(names = "--count", paramLabel = "N", description = "Stop after N arrival/departure lines.")
    Integer count;

    @Option(names = "--duration", converter = DurationConverter.class, description = "Stop after this long (e.g. 10s).")
    Duration duration;

    @Spec
    CommandSpec spec;

    private final ObjectMapper json = new ObjectMapper();

    @Override
    public Integer call() throws Exception {
        PrintWriter out = spec.commandLine().getOut();
        if (periodMs <= 0 || misses < 1 || timeoutMs <= 0 || (count != null && count < 1)) {
            spec.commandLine().getErr().println("pose reader: --period, --misses, --timeout and --count must be positive");
            return PoseCommand.EXIT_USAGE;
        }
        TagReader reader;
        try {
            if (target.llrp != null) {
                reader = LlrpReader.tcp(target.llrp, llrpConfig());
            } else {
                BriReaderConfig config = BriReaderConfig.defaults().withAntennas(antennas)
                        .withReplyTimeout(Duration.ofMillis(timeoutMs)).withEventReports(eventReports);
                reader = target.port != null ? BriReader.serial(target.port, baud, config) : BriReader.tcp(target.tcp, config);
            }
        } catch (IllegalArgumentException e) {
            spec.commandLine().getErr().println("pose reader: " + e.getMessage());
            return PoseCommand.EXIT_USAGE;
        }
        CountDownLatch done = new CountDownLatch(count == null ? Integer.MAX_VALUE : count);
        AtomicInteger printed = new AtomicInteger();
        if (status) reader.addConnectionListener(s -> print(out, statusLine(s)));
        TagPoller poller = new TagPoller(reader, Duration.ofMillis(periodMs), misses, new TagPoller.Listener() {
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
        Thread hook = new Thread(() -> {
            poller.stop();
            reader.close();
        }, "reader-shutdown");
        Runtime.getRuntime().addShutdownHook(hook);
        try {
            poller.start();
            if (duration != null) done.await(duration.toMillis(), TimeUnit.MILLISECONDS);
            else done.await();
        } finally {
            poller.stop();
            reader.close();
            try {
                Runtime.getRuntime().removeShutdownHook(hook);
            } catch (IllegalStateException ignored) {
                // already shutting down
            }
        }
        return count != null && printed.get() < count ? PoseCommand.EXIT_SOME_FAILED : PoseCommand.EXIT_OK;
    }

    private ObjectNode tagLine(String event, TagRead tag) {
        ObjectNode n = json.createObjectNode();
        n.put("event", event);
        n.put("epc", tag.epcHex());
        n.put("antenna", tag.antenna());
        if (tag.peakRssi().isPresent()) n.put("rssi", tag.peakRssi().getAsInt());
        n.put("time", tag.time().toString());
        return n;
    }

    /** LLRP: the same antennas and period; --timeout only when given (the LLRP default is longer). */
    private LlrpReaderConfig llrpConfig() {
        LlrpReaderConfig.Mode mode = switch (llrpMode.toLowerCase(java.util.Locale.ROOT)) {
            case "continuous" -> LlrpReaderConfig.Mode.CONTINUOUS;
            case "periodic" -> LlrpReaderConfig.Mode.PERIODIC;
            default -> throw new IllegalArgumentException("--llrp-mode must be continuous or periodic, not '" + llrpMode + "'");
        };
        LlrpReaderConfig c = LlrpReaderConfig.defaults().withAntennas(antennas).withMode(mode, Duration.ofMillis(periodMs));
        if (spec.commandLine().getParseResult().hasMatchedOption("--timeout")) c = c.withResponseTimeout(Duration.ofMillis(timeoutMs));
        return c;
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

package org.autoid.pose.app.cli;

import org.autoid.pose.adapter.reader.sim.BriSimulator;
import org.autoid.pose.adapter.reader.sim.SimConnection;
import org.autoid.pose.adapter.reader.sim.SimTag;
import org.autoid.pose.adapter.reader.sim.SimTcpServer;
import org.autoid.pose.adapter.reader.sim.llrp.LlrpSimulator;
import org.autoid.pose.app.cli.options.DurationConverter;
import org.autoid.pose.app.cli.options.ExitCodes;
import org.autoid.pose.app.cli.options.UsageErrors;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;
import picocli.CommandLine.ArgGroup;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;

import java.io.IOException;
import java.io.PrintWriter;
import java.net.InetAddress;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;

/**
 * {@code pose reader-sim}: a simulated Intermec BRI reader on a pty (one end of a socat pair)
 * or a TCP port, with a scripted set of tags and optional faults.
 */
@Command(name = "reader-sim", mixinStandardHelpOptions = true,
        description = {"Simulate an Intermec BRI reader on a pty or TCP port, or an LLRP reader on a TCP port.",
                "Example: pose reader-sim --tcp 2189 --tags tags.txt",
                "         pose reader-sim --llrp 5084 --tag 3005FB63AC1F3681EC880468:2",
                "         socat -d -d pty,raw,echo=0,link=/tmp/ttyA pty,raw,echo=0,link=/tmp/ttyB &",
                "         pose reader-sim --pty /tmp/ttyB --tag 3005FB63AC1F3681EC880468"})
public final class ReaderSimCommand implements java.util.concurrent.Callable<Integer> {
    private static final Logger log = LoggerFactory.getLogger(ReaderSimCommand.class);

    static final class Front {
        @Option(names = "--pty", paramLabel = "PATH", description = "Serve on this serial device / pty end.")
        String pty;

        @Option(names = "--tcp", paramLabel = "PORT", description = "Listen on this TCP port (0 = any free port; printed).")
        Integer tcp;

        @Option(names = "--llrp", paramLabel = "PORT", description = "An LLRP reader on this TCP port (5084 on real readers; 0 = any free port).")
        Integer llrp;
    }

    @ArgGroup(exclusive = true, multiplicity = "1")
    Front front;

    @Option(names = "--bind", defaultValue = "127.0.0.1", description = "Address for --tcp and --llrp (default ${DEFAULT-VALUE}).")
    String bind;

    @Option(names = "--tags", paramLabel = "FILE", description = "Tags file: lines 'EPC-hex [antenna] [from_ms] [to_ms]'.")
    Path tagsFile;

    @Option(names = "--tag", paramLabel = "EPC[:ANT]", description = "A tag always in the field (repeatable).")
    List<String> tags = new ArrayList<>();

    @Option(names = "--drop-every", paramLabel = "N", description = "Drop every N-th reply.")
    int dropEvery;

    @Option(names = "--corrupt-every", paramLabel = "N", description = "Corrupt a byte of every N-th reply.")
    int corruptEvery;

    @Option(names = "--delay", paramLabel = "MS", description = "Delay every reply by MS milliseconds.")
    long delayMs;

    @Option(names = "--disconnect-after", paramLabel = "N", description = "Drop the connection instead of the N-th reply.")
    int disconnectAfter;

    @Option(names = "--duration", converter = DurationConverter.class, description = "Stop after this long (default: run until killed).")
    Duration duration;

    @Spec
    CommandSpec spec;

    @Override
    public Integer call() throws Exception {
        PrintWriter out = spec.commandLine().getOut();
        List<SimTag> field = new ArrayList<>();
        try {
            if (tagsFile != null) field.addAll(org.autoid.pose.adapter.reader.sim.TagScript.load(tagsFile));
            for (String t : tags) {
                int colon = t.indexOf(':');
                field.add(colon < 0 ? SimTag.of(t) : SimTag.of(t.substring(0, colon), Integer.parseInt(t.substring(colon + 1))));
            }
        } catch (IOException | IllegalArgumentException e) {
            throw UsageErrors.of(spec, e.getMessage());
        }
        if (front.llrp != null) return serveLlrp(out, field);
        BriSimulator sim = new BriSimulator();
        sim.setTags(field);
        sim.faults().dropEvery(dropEvery).corruptEvery(corruptEvery).replyDelayMs(delayMs).disconnectAfter(disconnectAfter);
        CountDownLatch stop = new CountDownLatch(1);
        try (ShutdownHook h = ShutdownHook.install("reader-sim-shutdown", stop::countDown)) {
            if (front.tcp != null) {
                SimTcpServer server = sim.listenTcp(InetAddress.getByName(bind), front.tcp);
                out.println("reader-sim: BRI on " + bind + ":" + server.port() + ", " + field(sim) + " tags");
                out.flush();
                await(stop);
            } else {
                out.println("reader-sim: BRI on " + front.pty + ", " + field(sim) + " tags");
                out.flush();
                servePty(sim, stop);
            }
        } finally {
            sim.close();
        }
        return ExitCodes.OK;
    }

    /** {@code --llrp PORT}: the same tags and faults on the LLRP simulator. */
    private int serveLlrp(PrintWriter out, List<SimTag> field) throws Exception {
        LlrpSimulator sim = new LlrpSimulator();
        sim.setTags(field);
        sim.faults().dropEvery(dropEvery).corruptEvery(corruptEvery).replyDelayMs(delayMs).disconnectAfter(disconnectAfter);
        CountDownLatch stop = new CountDownLatch(1);
        Thread hook = new Thread(stop::countDown, "reader-sim-shutdown");
        Runtime.getRuntime().addShutdownHook(hook);
        try {
            SimTcpServer server = sim.listenTcp(InetAddress.getByName(bind), front.llrp);
            out.println("reader-sim: LLRP on " + bind + ":" + server.port() + ", " + field.size() + " tags");
            out.flush();
            await(stop);
        } finally {
            sim.close();
            try {
                Runtime.getRuntime().removeShutdownHook(hook);
            } catch (IllegalStateException ignored) {
                // shutting down
            }
        }
        return ExitCodes.OK;
    }

    private static int field(BriSimulator sim) {
        return sim.field().all().size();
    }

    private void await(CountDownLatch stop) throws InterruptedException {
        if (duration != null) stop.await(duration.toMillis(), TimeUnit.MILLISECONDS);
        else stop.await();
    }

    /** Keeps the pty served: if it goes away (socat restarted) the simulator reopens it. */
    private void servePty(BriSimulator sim, CountDownLatch stop) throws InterruptedException {
        long end = duration == null ? Long.MAX_VALUE : System.nanoTime() + duration.toNanos();
        while (stop.getCount() > 0 && System.nanoTime() < end) {
            try {
                SimConnection c = sim.serveSerial(front.pty);
                while (c.isOpen() && stop.getCount() > 0 && System.nanoTime() < end) {
                    c.awaitClosed(100, TimeUnit.MILLISECONDS);
                }
                c.close();
            } catch (IOException e) {
                log.warn("cannot open {}: {}; retrying", front.pty, e.getMessage());
                stop.await(500, TimeUnit.MILLISECONDS);
            }
        }
    }
}

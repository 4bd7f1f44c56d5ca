package org.autoid.pose.app.cli;

import org.autoid.pose.adapter.reader.BriReaderConfig;
import org.autoid.pose.adapter.reader.sim.BriSimulator;
import org.autoid.pose.adapter.reader.sim.SimTag;
import org.autoid.pose.app.cli.options.ExitCodes;
import org.autoid.pose.station.OnsChoice;
import org.autoid.pose.station.ReaderChoice;
import org.autoid.pose.station.SimulatedStation;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import picocli.CommandLine;

import java.nio.file.Path;
import java.time.Duration;
import java.util.List;

import static org.assertj.core.api.Assertions.assertThat;

/**
 * The options several commands share (mixins): the same names in every command (aliases), the
 * same value forms ({@code --period 250ms | 1s | 250}), and every bad value a usage error: exit 2
 * and one line {@code pose <command>: <what was wrong>}.
 */
class SharedOptionsCliTest {
    @TempDir Path dir;

    static Object parsed(String... args) {
        CommandLine.ParseResult pr = PoseCommand.commandLine().parseArgs(PoseCommand.rewriteModeFlags(args));
        while (pr.hasSubcommand()) pr = pr.subcommand();
        return pr.commandSpec().userObject();
    }

    static void assertUsageError(String expectedStart, String fragment, String... args) {
        StationCliTest.Run r = StationCliTest.run(args);
        assertThat(r.code()).as(String.join(" ", args) + "\n" + r.err()).isEqualTo(ExitCodes.USAGE);
        assertThat(r.err().strip().lines()).as(String.join(" ", args)).hasSize(1);
        assertThat(r.err().strip()).as(String.join(" ", args)).startsWith(expectedStart).contains(fragment);
    }

    @Test
    void badValuesAreUsageErrorsInEveryCommand() {
        String img = dir.resolve("a.png").toString(), cam = dir.resolve("c.json").toString(), pml = dir.resolve("b.pml").toString();
        assertUsageError("pose bench: ", "--size must be WxH", "bench", "--size", "abc");
        assertUsageError("pose station: ", "--size must be WxH", "station", "--size", "abc");
        assertUsageError("pose station: ", "--size must be WxH", "station", "--size", "8x8");
        assertUsageError("pose bench: ", "is not a folder", "bench", dir.resolve("none").toString());
        assertUsageError("pose station: ", "--model must be exact or paper", "station", "--model", "fisheye");
        assertUsageError("pose batch: ", "--model must be exact or paper", "--batch", img, "--camera", cam, "--pml", pml, "--model", "fisheye");
        assertUsageError("pose batch: ", "--polarity must be auto, light or dark", "batch", img, "--camera", cam, "--pml", pml, "--polarity", "grey");
        assertUsageError("pose calibrate: ", "--polarity must be auto, light or dark",
                "calibrate", "--sheet", "letter", "--out", cam, "--images", img, "--polarity", "grey");
        assertUsageError("pose markers: ", "--polarity must be light or dark", "markers", "--calibration", "--out", dir.resolve("c.svg").toString(),
                "--polarity", "auto");
        assertUsageError("pose reader: ", "--period must be a duration", "reader", "--tcp", "127.0.0.1", "--period", "soon");
        assertUsageError("pose reader: ", "--period must be positive", "reader", "--tcp", "127.0.0.1", "--period", "0");
        assertUsageError("pose station: ", "--period must be positive", "station", "--period", "0ms");
        assertUsageError("pose reader: ", "1..65535", "reader", "--tcp", "127.0.0.1:0");
        assertUsageError("pose reader: ", "--port", "reader");
        assertUsageError("pose station: ", "--count must be >= 1", "--station", "--count", "0");
        assertUsageError("pose reader: ", "--count must be >= 1", "reader", "--tcp", "127.0.0.1", "--count", "0");
        assertUsageError("pose station: ", "--duration must be a duration", "station", "--duration", "later");
        assertUsageError("pose station: ", "--fps must be >= 0", "station", "--fps", "-1");
        assertUsageError("pose station: ", "1..65535", "station", "--ons-server", "127.0.0.1:99999");
        assertUsageError("pose station: ", "mutually exclusive", "station", "--ons-server", "127.0.0.1", "--ons-table", "t.txt");
        assertUsageError("pose station: ", "mutually exclusive", "station", "--reader", "/dev/ttyS9", "--reader-tcp", "127.0.0.1");
        assertUsageError("pose station: ", "mutually exclusive", "station", "--sim", "--mjpeg", "http://127.0.0.1:1/");
        assertUsageError("pose station: ", "--ons-timeout must be positive", "station", "--ons-timeout", "0");
        assertUsageError("pose station: ", "not a valid ONS root", "station", "--ons-root", "a..b");
        assertUsageError("pose station: ", "--epc", "station", "--epc", "nonsense");
        assertUsageError("pose station: ", "cannot write --epcis", "station", "--epcis", dir.resolve("no/such/dir/e.jsonl").toString());
        assertUsageError("pose ons resolve: ", "--ons-timeout must be positive", "ons", "resolve", "urn:epc:id:gid:1.1.1", "--timeout-ms", "0");
        assertUsageError("pose ons resolve: ", "not a valid ONS root", "ons", "resolve", "urn:epc:id:gid:1.1.1", "--root", "a..b");
        assertUsageError("pose ons resolve: ", "mutually exclusive", "ons", "resolve", "urn:epc:id:gid:1.1.1", "--server", "127.0.0.1", "--table", "t");
        assertUsageError("pose epc: ", "give a subcommand", "epc");
        assertUsageError("pose bench: ", "'abc' is not an int", "bench", "--frames", "abc");
        assertUsageError("pose render: ", "no suite 'nope'", "render", "--suite", "nope:2", "--out", dir.resolve("r").toString());
        assertUsageError("pose render: ", "is not NAME[:COUNT]", "render", "--suite", "nominal:x", "--out", dir.resolve("r").toString());
        assertUsageError("pose accuracy: ", "no suite 'nope'", "accuracy", "--suite", "nope");
        assertUsageError("pose accuracy: ", "--count must be >= 1", "accuracy", "--count", "0");
        assertUsageError("pose reader-sim: ", "30X", "reader-sim", "--tcp", "0", "--tag", "30X");
    }

    @Test
    void theReaderHasTheSameNamesInTheReaderAndTheStationCommands() {
        for (String cmd : List.of("reader", "station")) {
            for (String name : List.of("--reader", "--port")) {
                ReaderChoice c = readerChoice(cmd, name, "/dev/ttyS7", "--baud", "57600");
                assertThat(c).as(cmd + " " + name).isInstanceOf(ReaderChoice.Serial.class);
                assertThat(((ReaderChoice.Serial) c).port()).isEqualTo("/dev/ttyS7");
                assertThat(((ReaderChoice.Serial) c).baud()).isEqualTo(57600);
            }
            for (String name : List.of("--reader-tcp", "--tcp")) {
                ReaderChoice c = readerChoice(cmd, name, "192.168.1.50:2190");
                assertThat(c).as(cmd + " " + name).isInstanceOf(ReaderChoice.Tcp.class);
                assertThat(((ReaderChoice.Tcp) c).address()).hasToString("192.168.1.50:2190");
            }
        }
        assertThat(readerChoice("station", "--reader", "sim")).isInstanceOf(ReaderChoice.Simulator.class);
        assertThat(((StationCommand) parsed("station")).readerOptions.choice(BriReaderConfig.defaults(), SimulatedStation.SAMPLE_EPC_HEX))
                .isEqualTo(ReaderChoice.simulator());
    }

    private static ReaderChoice readerChoice(String cmd, String... args) {
        String[] all = new String[args.length + 1];
        all[0] = cmd;
        System.arraycopy(args, 0, all, 1, args.length);
        Object o = parsed(all);
        var options = o instanceof StationCommand s ? s.readerOptions : ((ReaderCommand) o).readerOptions;
        return options.choice(BriReaderConfig.defaults(), SimulatedStation.SAMPLE_EPC_HEX);
    }

    @Test
    void periodTakesADurationOrMillisecondsInBothCommands() {
        for (String[] v : new String[][] {{"250ms", "250"}, {"1s", "1000"}, {"250", "250"}, {"PT0.5S", "500"}}) {
            StationCommand s = (StationCommand) parsed("station", "--period", v[0]);
            ReaderCommand r = (ReaderCommand) parsed("reader", "--tcp", "127.0.0.1", "--period", v[0]);
            assertThat(s.readerOptions.period()).as("station --period " + v[0]).isEqualTo(Duration.ofMillis(Long.parseLong(v[1])));
            assertThat(r.readerOptions.period()).as("reader --period " + v[0]).isEqualTo(Duration.ofMillis(Long.parseLong(v[1])));
        }
        assertThat(((StationCommand) parsed("station")).readerOptions.period()).isEqualTo(Duration.ofMillis(250));
        assertThat(((ReaderCommand) parsed("reader", "--tcp", "h")).readerOptions.period()).isEqualTo(Duration.ofMillis(250));
    }

    @Test
    void theOnsHasTheSameNamesInTheStationAndTheOnsCommands() {
        for (String[] names : new String[][] {{"--ons-server", "--ons-root", "--ons-timeout"}, {"--server", "--root", "--timeout-ms"}}) {
            for (boolean station : new boolean[] {true, false}) {
                String[] head = station ? new String[] {"station"} : new String[] {"ons", "resolve", "urn:epc:id:gid:1.1.1"};
                String[] tail = {names[0], "127.0.0.1:5353", names[1], "Example.ORG.", names[2], "1500"};
                OnsChoice c = onsChoice(concat(head, tail));
                assertThat(c).as(String.join(" ", concat(head, tail))).isEqualTo(new OnsChoice.DnsServer("127.0.0.1:5353", "example.org", Duration.ofMillis(1500)));
            }
        }
        for (String name : List.of("--ons-table", "--table")) {
            assertThat(onsChoice("station", name, "t.txt")).isEqualTo(new OnsChoice.TableFile(Path.of("t.txt"), "onsepc.com"));
            assertThat(onsChoice("ons", "resolve", "urn:epc:id:gid:1.1.1", name, "t.txt")).isEqualTo(new OnsChoice.TableFile(Path.of("t.txt"), "onsepc.com"));
        }
        // the defaults are the ONS adapter's, written nowhere else
        assertThat(onsChoice("station", "--ons-server", "127.0.0.1")).isEqualTo(OnsChoice.dns("127.0.0.1"));
        assertThat(onsChoice("station", "--ons-timeout", "2s", "--ons-server", "127.0.0.1"))
                .isEqualTo(new OnsChoice.DnsServer("127.0.0.1", "onsepc.com", Duration.ofSeconds(2)));
        assertThat(onsChoice("station")).isEqualTo(OnsChoice.embedded());
    }

    private static OnsChoice onsChoice(String... args) {
        Object o = parsed(args);
        var options = o instanceof StationCommand s ? s.onsOptions : ((OnsCommand.Resolve) o).ons;
        return options.choice();
    }

    private static String[] concat(String[] a, String[] b) {
        String[] r = new String[a.length + b.length];
        System.arraycopy(a, 0, r, 0, a.length);
        System.arraycopy(b, 0, r, a.length, b.length);
        return r;
    }

    @Test
    void theStationReadsATcpReaderNamedTheReaderCommandsWay() throws Exception {
        try (BriSimulator sim = new BriSimulator()) {
            sim.setTags(List.of(SimTag.of(SimulatedStation.SAMPLE_EPC_HEX, 1)));
            var tcp = sim.listenTcp(0);
            StationCliTest.Run r = StationCliTest.run("--station", "--sim", "--tcp", "127.0.0.1:" + tcp.port(), "--period", "100",
                    "--count", "5", "--duration", "60s");
            assertThat(r.code()).as(r.err()).isZero();
            assertThat(StationCliTest.lines(r.out())).hasSize(5);
            assertThat(r.err()).contains("tag arrived: urn:epc:id:gid:95100000.12345.1");
            ReaderCliTest.Run rr = ReaderCliTest.run("reader", "--reader-tcp", "127.0.0.1:" + tcp.port(), "--period", "50ms",
                    "--count", "1", "--duration", "30s");
            assertThat(rr.exit()).as(rr.err()).isZero();
            assertThat(rr.out()).contains("\"event\":\"arrival\"", "\"epc\":\"" + SimulatedStation.SAMPLE_EPC_HEX + "\"");
        }
    }
}

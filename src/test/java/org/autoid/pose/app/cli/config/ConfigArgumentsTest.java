package org.autoid.pose.app.cli.config;

import org.autoid.pose.app.cli.PoseCommand;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.OptionSpec;
import picocli.CommandLine.Option;

import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.PosixFilePermissions;
import java.util.Arrays;
import java.util.Map;
import java.util.TreeMap;
import java.util.concurrent.Callable;

import static org.assertj.core.api.Assertions.assertThat;

class ConfigArgumentsTest {
    @TempDir
    Path dir;

    static final Path SAMPLES = Path.of("samples").toAbsolutePath();

    record Run(int code, String out, String err) {}

    static Run run(CommandLine cl, String... args) {
        StringWriter out = new StringWriter(), err = new StringWriter();
        cl.setOut(new PrintWriter(out));
        cl.setErr(new PrintWriter(err));
        int code = PoseCommand.run(cl, args);
        return new Run(code, out.toString(), err.toString());
    }

    Path file(String name, String text, String mode) throws Exception {
        Path f = dir.resolve(name);
        Files.writeString(f, text, StandardCharsets.UTF_8);
        Files.setPosixFilePermissions(f, PosixFilePermissions.fromString(mode));
        return f;
    }

    /** Every option value the station command ends up with, after parsing {@code args}. */
    static Map<String, String> stationOptions(String... args) throws ConfigException {
        CommandLine cl = PoseCommand.commandLine();
        cl.parseArgs(ConfigArguments.expand(cl, args));
        Map<String, String> values = new TreeMap<>();
        for (OptionSpec o : cl.getSubcommands().get("station").getCommandSpec().options()) {
            Object v = o.getValue();
            values.put(o.longestName(), v instanceof Object[] a ? Arrays.toString(a) : String.valueOf(v));
        }
        return values;
    }

    @Test
    void aConfigFileGivesTheSameStationAsTheSameOptionsOnTheCommandLine() throws Exception {
        Path conf = file("station-a.conf", """
                # the station at table A
                frames = %s
                once = true
                camera = %s
                fps = 5
                size = 640x480
                model = paper
                ons-table : %s
                lookup-timeout = 2s
                period = 100ms
                epcis = %s
                read-point = urn:epc:id:sgln:0614141.00777.A
                quiet = yes
                bench = false
                """.formatted(SAMPLES, SAMPLES.resolve("camera.json"), SAMPLES.resolve("ons-table.txt"), dir.resolve("epcis.jsonl")), "rw-r--r--");
        Map<String, String> fromFile = stationOptions("station", "--config", conf.toString());
        Map<String, String> fromLine = stationOptions("station", "--frames", SAMPLES.toString(), "--once", "--camera", SAMPLES.resolve("camera.json").toString(),
                "--fps", "5", "--size", "640x480", "--model", "paper", "--ons-table", SAMPLES.resolve("ons-table.txt").toString(),
                "--lookup-timeout", "2s", "--period", "100ms", "--epcis", dir.resolve("epcis.jsonl").toString(),
                "--read-point", "urn:epc:id:sgln:0614141.00777.A", "--quiet");
        assertThat(fromFile).isEqualTo(fromLine);
        // and not what the defaults give: the file did set them
        assertThat(fromFile).isNotEqualTo(stationOptions("station"));
        assertThat(fromFile).containsEntry("--fps", "5.0").containsEntry("--frames", SAMPLES.toString()).containsEntry("--quiet", "true");
    }

    @Test
    void optionsOnTheCommandLineWinOverTheFileAlsoAcrossAnExclusiveGroup() throws Exception {
        Path conf = file("s.conf", "sim = true\nfps = 5\nsize = 640x480\n", "rw-r--r--");
        // --fps under its own name, --frames against the file's --sim (one of the exclusive camera sources)
        Map<String, String> v = stationOptions("station", "--fps", "7", "--config=" + conf, "--frames", SAMPLES.toString());
        assertThat(v).containsEntry("--fps", "7.0").containsEntry("--size", "640x480").containsEntry("--frames", SAMPLES.toString())
                .containsEntry("--sim", "false");
    }

    @Test
    void theStationRunsFromItsConfigFile() throws Exception {
        Path conf = file("sim.conf", "sim = true\nfps = 30\ncount = 3\nquiet = true\n", "rw-r-----");
        Run r = run(PoseCommand.commandLine(), "station", "--config", conf.toString());
        assertThat(r.code()).as(r.err()).isZero();
        assertThat(r.out().lines().filter(l -> l.startsWith("{\"image\"")).count()).isEqualTo(3);
        assertThat(r.err()).doesNotContain("frames captured"); // quiet = true reached the station
    }

    @Test
    void aBatchFromAConfigFileWritesWhatTheSameOptionsWrite() throws Exception {
        Path viaFile = dir.resolve("via-file.jsonl"), viaLine = dir.resolve("via-line.jsonl"), unused = dir.resolve("unused.jsonl");
        // relative paths in the file are relative to the file's folder
        Files.copy(SAMPLES.resolve("camera.json"), dir.resolve("camera.json"));
        Path conf = file("batch.conf", "camera = camera.json\npml = %s\nout = %s\nquiet = true\nthreads = 2\n"
                .formatted(SAMPLES.resolve("box.pml"), unused), "rw-r--r--");
        Run a = run(PoseCommand.commandLine(), "--batch", SAMPLES.toString(), "--config", conf.toString(), "--out", viaFile.toString());
        assertThat(a.code()).as(a.err()).isZero();
        Run b = run(PoseCommand.commandLine(), "--batch", SAMPLES.toString(), "--camera", SAMPLES.resolve("camera.json").toString(),
                "--pml", SAMPLES.resolve("box.pml").toString(), "--out", viaLine.toString(), "--quiet", "--threads", "2");
        assertThat(b.code()).as(b.err()).isZero();
        assertThat(Files.readString(viaFile)).isNotEmpty().isEqualTo(Files.readString(viaLine));
        assertThat(unused).doesNotExist(); // --out on the command line won
    }

    @Test
    void badFilesAreRefusedNamingTheFileAndTheKey() throws Exception {
        Path typo = file("typo.conf", "camra = camera.json\n", "rw-r--r--");
        Run r = run(PoseCommand.commandLine(), "station", "--config", typo.toString());
        assertThat(r.code()).isEqualTo(2);
        assertThat(r.err()).contains("pose station: --config " + typo).contains("'camra' is not an option of pose station");

        Path twice = file("twice.conf", "fps = 5\nfps = 6\n", "rw-r--r--");
        assertThat(run(PoseCommand.commandLine(), "station", "--config", twice.toString()).err()).contains("key given twice: fps");

        Path sw = file("switch.conf", "once = maybe\n", "rw-r--r--");
        assertThat(run(PoseCommand.commandLine(), "station", "--config", sw.toString()).err()).contains("'once' is a switch: true or false, not maybe");

        Run missing = run(PoseCommand.commandLine(), "station", "--config", dir.resolve("nope.conf").toString());
        assertThat(missing.code()).isEqualTo(2);
        assertThat(missing.err()).contains("nope.conf: no such file");

        assertThat(run(PoseCommand.commandLine(), "--config", typo.toString(), "station").err()).contains("--config goes after the subcommand");
        assertThat(run(PoseCommand.commandLine(), "station", "--help").out()).contains("--config=FILE");
    }

    /** Stands in for the MQTT options of issue 14's site and station: the check works on any command's options. */
    @Command(name = "mqtt-demo")
    static final class MqttDemo implements Callable<Integer> {
        @Option(names = "--mqtt") String mqtt;
        @Option(names = "--mqtt-username") String username;
        @Option(names = "--mqtt-password") String password;
        @Option(names = "--mqtt-credentials") Path credentials;

        @Override
        public Integer call() {
            System.setProperty("mqtt-demo.ran", mqtt + " " + username + " " + credentials);
            return 0;
        }
    }

    static CommandLine withMqttDemo() {
        return PoseCommand.commandLine().addSubcommand(new MqttDemo());
    }

    @Test
    void aConfigFileHoldingMqttCredentialsThatOthersCanReadIsRefused() throws Exception {
        String text = "mqtt = tcp://127.0.0.1:1883\nmqtt-username = station7\nmqtt-password = s3cret\n";
        Path open = file("site.conf", text, "rw-r--r--");
        Run r = run(withMqttDemo(), "mqtt-demo", "--config", open.toString());
        assertThat(r.code()).isEqualTo(2);
        assertThat(r.err()).contains("pose mqtt-demo: --config " + open + " holds credentials (mqtt-username, mqtt-password) but is readable by others (mode rw-r--r--)")
                .contains("chmod o-rwx " + open).doesNotContain("s3cret");
        System.clearProperty("mqtt-demo.ran");

        Path closed = file("site-private.conf", text, "rw-r-----");
        Run ok = run(withMqttDemo(), "mqtt-demo", "--config", closed.toString());
        assertThat(ok.code()).as(ok.err()).isZero();
        assertThat(System.getProperty("mqtt-demo.ran")).isEqualTo("tcp://127.0.0.1:1883 station7 null");
    }

    @Test
    void anMqttCredentialsFileThatOthersCanReadIsRefusedFromTheFileOrTheCommandLine() throws Exception {
        Path creds = file("mqtt.credentials", "station7\ns3cret\n", "rw-r--r--"); // issue 14's format: user, password
        Path conf = file("site.conf", "mqtt = tcp://127.0.0.1:1883\nmqtt-credentials = mqtt.credentials\n", "rw-r--r--");
        Run viaFile = run(withMqttDemo(), "mqtt-demo", "--config", conf.toString());
        assertThat(viaFile.code()).isEqualTo(2);
        assertThat(viaFile.err()).contains("--mqtt-credentials " + creds + " holds credentials").contains("readable by others");
        Run viaLine = run(withMqttDemo(), "mqtt-demo", "--mqtt-credentials", creds.toString());
        assertThat(viaLine.code()).isEqualTo(2);
        assertThat(viaLine.err()).contains("readable by others");

        System.clearProperty("mqtt-demo.ran");
        Files.setPosixFilePermissions(creds, PosixFilePermissions.fromString("rw-------"));
        Run ok = run(withMqttDemo(), "mqtt-demo", "--config", conf.toString());
        assertThat(ok.code()).as(ok.err()).isZero();
        assertThat(System.getProperty("mqtt-demo.ran")).isEqualTo("tcp://127.0.0.1:1883 null " + creds);
    }
}

package org.autoid.pose.app.cli.options;

import org.autoid.pose.adapter.net.HostPort;
import org.autoid.pose.adapter.reader.BriReaderConfig;
import org.autoid.pose.adapter.reader.SerialLink;
import org.autoid.pose.adapter.reader.TcpLink;
import org.autoid.pose.station.ReaderChoice;
import picocli.CommandLine.ArgGroup;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;

import java.time.Duration;

/**
 * The RFID reader: a serial port ({@code --reader}/{@code --port}), a network reader
 * ({@code --reader-tcp}/{@code --tcp}) or the simulator ({@code --reader sim}); both spellings
 * are accepted everywhere. Plus the serial speed and the poll period.
 */
public final class ReaderOptions {
    @Spec(Spec.Target.MIXEE) CommandSpec mixee;

    static final class Target {
        @Option(names = {"--reader", "--port"}, paramLabel = "PORT|sim",
                description = "BRI reader on a serial port (e.g. /dev/ttyUSB0, COM3), or 'sim': the simulated reader.")
        String serial;

        @Option(names = {"--reader-tcp", "--tcp"}, paramLabel = "HOST[:PORT]", description = "BRI reader over TCP (port 2189 by default).")
        String tcp;
    }

    @ArgGroup(exclusive = true)
    Target target;

    @Option(names = "--baud", paramLabel = "BAUD", description = "Serial speed (default ${DEFAULT-VALUE}; 8N1).")
    int baud = SerialLink.DEFAULT_BAUD;

    private Duration period = Duration.ofMillis(250);

    @Option(names = "--period", paramLabel = "D", converter = DurationConverter.class,
            description = "Reader poll period: a duration (250ms, 1s) or a number of milliseconds (default 250ms).")
    void period(Duration d) {
        if (d == null) return;
        if (d.isNegative() || d.isZero()) throw UsageErrors.of(mixee, "--period must be positive, was " + d.toMillis() + " ms");
        period = d;
    }

    /** True when a reader was named (a port, 'sim' or a TCP address). */
    public boolean given() {
        return target != null && (target.serial != null || target.tcp != null);
    }

    public Duration period() {
        return period;
    }

    /**
     * The chosen reader with {@code config} (the simulator, with the tag {@code simEpcHex}, when
     * none was named or the port is 'sim'). A bad address is a usage error.
     */
    public ReaderChoice choice(BriReaderConfig config, String simEpcHex) {
        if (baud <= 0) throw UsageErrors.of(mixee, "--baud must be positive, was " + baud);
        if (target != null && target.tcp != null) {
            try {
                HostPort.parse(target.tcp, TcpLink.DEFAULT_PORT);
            } catch (IllegalArgumentException e) {
                throw UsageErrors.of(mixee, "--reader-tcp: " + e.getMessage());
            }
            return new ReaderChoice.Tcp(target.tcp, config);
        }
        if (target != null && target.serial != null && !target.serial.equalsIgnoreCase("sim")) {
            if (target.serial.isBlank()) throw UsageErrors.of(mixee, "--reader: give a serial port");
            return new ReaderChoice.Serial(target.serial, baud, config);
        }
        return new ReaderChoice.Simulator(simEpcHex);
    }
}

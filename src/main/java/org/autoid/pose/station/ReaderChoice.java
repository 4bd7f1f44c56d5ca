package org.autoid.pose.station;

import org.autoid.pose.adapter.net.HostPort;
import org.autoid.pose.adapter.reader.BriReader;
import org.autoid.pose.adapter.reader.BriReaderConfig;
import org.autoid.pose.adapter.reader.SerialLink;
import org.autoid.pose.adapter.reader.TagReader;
import org.autoid.pose.adapter.reader.TcpLink;
import org.autoid.pose.adapter.reader.sim.BriSimulator;
import org.autoid.pose.adapter.reader.sim.SimTag;

import java.util.List;
import java.util.Objects;

/**
 * Which RFID reader a station reads (paper §5.2 step 1). Each kind is one record with its own
 * {@link #open}; a new kind of reader (LLRP, ...) is one more record here. The
 * {@link StationBuilder} opens the choice; the station closes the reader it is given.
 */
public interface ReaderChoice {
    /**
     * Makes the reader (it connects when the station starts polling); anything else the reader
     * needs to live goes to {@code owned}. Bad settings are {@link IllegalArgumentException}s.
     */
    TagReader open(Owned owned);

    /** Shown in messages: "simulator", "serial /dev/ttyUSB0", "tcp host:2189". */
    String describe();

    /** The simulated BRI reader with the sample box's tag. */
    static ReaderChoice simulator() {
        return new Simulator(SimulatedStation.SAMPLE_EPC_HEX);
    }

    /** A BRI reader on a serial port at 115200 baud 8N1, default reader settings. */
    static ReaderChoice serial(String port) {
        return new Serial(port, SerialLink.DEFAULT_BAUD, BriReaderConfig.defaults());
    }

    /** A network BRI reader ({@code host[:port]}, port 2189 by default), default reader settings. */
    static ReaderChoice tcp(String hostPort) {
        return new Tcp(hostPort, BriReaderConfig.defaults());
    }

    /**
     * The simulated BRI reader. With {@link CameraChoice.SimulatedRig} it shares the rig's scene
     * (the tag is read while the box is in the antenna field); with any other camera its one tag
     * is always in the field.
     *
     * @param epcHex the tag's EPC (hex)
     */
    record Simulator(String epcHex) implements ReaderChoice {
        public Simulator {
            Objects.requireNonNull(epcHex, "epcHex");
        }

        @Override
        public TagReader open(Owned owned) {
            BriSimulator bs = owned.add(new BriSimulator());
            bs.setTags(List.of(SimTag.of(epcHex, 1)));
            return bs.newInProcessReader(BriReaderConfig.defaults());
        }

        @Override
        public String describe() {
            return "simulator";
        }
    }

    /** A BRI reader on a serial port ({@code /dev/ttyUSB0}, {@code COM3}). */
    record Serial(String port, int baud, BriReaderConfig config) implements ReaderChoice {
        public Serial {
            Objects.requireNonNull(config, "config");
        }

        @Override
        public TagReader open(Owned owned) {
            if (port == null || port.isBlank()) throw new IllegalArgumentException("reader: give a serial port");
            return BriReader.serial(port.strip(), baud, config);
        }

        @Override
        public String describe() {
            return "serial " + port;
        }
    }

    /** A network BRI reader. */
    record Tcp(String hostPort, BriReaderConfig config) implements ReaderChoice {
        public Tcp {
            Objects.requireNonNull(config, "config");
        }

        /** The address, parsed (port 2189 if none is given). */
        public HostPort address() {
            return HostPort.parse(hostPort, TcpLink.DEFAULT_PORT);
        }

        @Override
        public TagReader open(Owned owned) {
            if (hostPort == null || hostPort.isBlank()) throw new IllegalArgumentException("reader: give a host[:port]");
            HostPort a = address();
            return BriReader.tcp(a.host(), a.port(), config);
        }

        @Override
        public String describe() {
            return "tcp " + hostPort;
        }
    }
}

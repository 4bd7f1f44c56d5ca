package org.autoid.pose.adapter.reader;

import com.fazecast.jSerialComm.SerialPort;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

import java.io.IOException;

/**
 * BRI over RS-232 via jSerialComm. The BRI manual's default line is 115200 baud, 8N1, no flow
 * control (19200/38400/57600 are the other speeds). Reads poll with a short
 * timeout so a silent reader (cable pulled) shows up as missing replies, not a hung thread.
 */
public final class SerialLink implements BriLink {
    private static final Logger log = LoggerFactory.getLogger(SerialLink.class);

    public static final int DEFAULT_BAUD = 115200;
    static final int POLL_MS = 10;
    static final int WRITE_TIMEOUT_MS = 1000;

    private final SerialPort port;
    private final String name;
    private volatile boolean closed;

    private SerialLink(SerialPort port, String name) {
        this.port = port;
        this.name = name;
    }

    /** An opener for {@link BriReader}: opens {@code portName} at {@code baud}, 8N1, on every connect. */
    public static Opener opener(String portName, int baud) {
        return () -> open(portName, baud);
    }

    public static SerialLink open(String portName, int baud) throws IOException {
        SerialPort port;
        try {
            port = SerialPort.getCommPort(portName);
        } catch (RuntimeException e) {
            throw new IOException("no serial port " + portName + ": " + e.getMessage(), e);
        }
        port.setComPortParameters(baud, 8, SerialPort.ONE_STOP_BIT, SerialPort.NO_PARITY);
        port.setFlowControl(SerialPort.FLOW_CONTROL_DISABLED);
        // Non-blocking reads polled every millisecond or two: jSerialComm's blocking read timeouts
        // go through termios VTIME, whose 100 ms granularity would add ~100 ms to every reply.
        port.setComPortTimeouts(SerialPort.TIMEOUT_NONBLOCKING | SerialPort.TIMEOUT_WRITE_BLOCKING,
                0, WRITE_TIMEOUT_MS);
        // No "safety sleep" before opening: it only helps some USB adapters on Windows and costs every reconnect.
        if (!port.openPort(0)) {
            throw new IOException("cannot open serial port " + portName + " (error " + port.getLastErrorCode()
                    + " at " + port.getLastErrorLocation() + "; does it exist, and is the user in group dialout?)");
        }
        // Bytes left in the driver's buffers from before (a half reply, line noise at power-up)
        // would otherwise be read as the answer to our first command.
        port.flushIOBuffers();
        log.debug("opened serial port {} at {} baud 8N1", portName, baud);
        return new SerialLink(port, portName);
    }

    @Override
    public int read(byte[] buffer) throws IOException {
        long deadline = System.nanoTime() + POLL_MS * 1_000_000L;
        while (true) {
            if (closed) return -1;
            int n = port.readBytes(buffer, buffer.length);
            if (n < 0) {
                throw new IOException("serial port " + name + " failed (error " + port.getLastErrorCode() + ")");
            }
            if (n > 0 || System.nanoTime() - deadline >= 0) return n;
            try {
                Thread.sleep(1);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                throw new IOException("interrupted while reading " + name);
            }
        }
    }

    @Override
    public void write(byte[] data) throws IOException {
        if (closed) throw new IOException("serial port " + name + " is closed");
        int n = port.writeBytes(data, data.length);
        if (n != data.length) {
            throw new IOException("serial port " + name + ": wrote " + n + " of " + data.length + " bytes");
        }
    }

    @Override
    public String describe() {
        return name;
    }

    @Override
    public synchronized void close() {
        if (closed) return;
        closed = true;
        port.closePort();
    }
}

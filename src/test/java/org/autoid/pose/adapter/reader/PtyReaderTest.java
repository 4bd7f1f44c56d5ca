package org.autoid.pose.adapter.reader;

import org.junit.jupiter.api.io.TempDir;

import java.nio.file.Path;
import java.time.Duration;

/**
 * The jSerialComm driver against the simulator across a socat pty pair: the simulator
 * opens one end (with jSerialComm too), the driver the other, as with a null-modem cable.
 * Killing socat stands for pulling a USB-serial adapter: the device node disappears and the
 * driver has to reopen it by name when it comes back.
 */
class PtyReaderTest extends ReaderTransportContract {
    @TempDir
    Path dir;
    private SocatPtyPair pty;

    /** socat relays through two ptys; leave room for a scheduler hiccup (250 ms failed twice under load 9). */
    @Override
    Duration replyTimeout() {
        return Duration.ofMillis(500);
    }

    @Override
    void startFarEnd() throws Exception {
        if (pty == null) pty = new SocatPtyPair(dir);
        else pty.start();
        sim.serveSerial(pty.deviceEnd());
    }

    @Override
    BriLink.Opener opener() {
        return SerialLink.opener(pty.hostEnd(), SerialLink.DEFAULT_BAUD);
    }

    @Override
    void killFarEnd() throws Exception {
        if (sim != null) sim.disconnectAll();
        if (pty != null) pty.kill();
    }

    @Override
    void afterSimDisconnect() throws Exception {
        // The simulator closed its end; socat may or may not have noticed. Replug the "cable".
        pty.kill();
        startFarEnd();
    }
}

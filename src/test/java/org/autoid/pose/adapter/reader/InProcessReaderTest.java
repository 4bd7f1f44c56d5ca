package org.autoid.pose.adapter.reader;

import java.io.IOException;

/** The driver against the simulator through an in-memory pipe (how the GUI and samples use it). */
class InProcessReaderTest extends ReaderTransportContract {
    private volatile boolean up;

    @Override
    void startFarEnd() {
        up = true;
    }

    @Override
    BriLink.Opener opener() {
        return () -> {
            if (!up) throw new IOException("simulator is down");
            return sim.connectInProcess();
        };
    }

    @Override
    void killFarEnd() {
        up = false;
        if (sim != null) sim.disconnectAll();
    }
}

package org.autoid.pose.adapter.reader;

import org.autoid.pose.adapter.reader.sim.SimTcpServer;

/** The driver against the simulator over TCP on 127.0.0.1 (a network reader's port 2189, here a free port). */
class TcpReaderTest extends ReaderTransportContract {
    private SimTcpServer server;
    private int port;

    @Override
    void startFarEnd() throws Exception {
        server = sim.listenTcp(port);
        port = server.port();
    }

    @Override
    BriLink.Opener opener() {
        return TcpLink.opener("127.0.0.1", port, 500);
    }

    @Override
    void killFarEnd() {
        if (server != null) server.close();
        server = null;
        if (sim != null) sim.disconnectAll();
    }
}

package org.autoid.pose.testing;

import org.autoid.pose.adapter.mqtt.MosquittoBroker;

import java.io.IOException;
import java.nio.file.Path;

/** A real Mosquitto for one test class, on a free loopback port (skips, or fails under CI=true, when it is not installed). */
public final class Mosquitto {
    private Mosquitto() {}

    public static MosquittoBroker start(Path dir, Path passwordFile) throws IOException, InterruptedException {
        Path exe = Tools.requireTool("mosquitto");
        MosquittoBroker b = new MosquittoBroker(exe, dir, Tools.freeTcpPort(), passwordFile);
        b.start();
        return b;
    }
}

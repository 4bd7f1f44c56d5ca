package org.autoid.pose.app.gui;

import javafx.beans.property.BooleanProperty;
import javafx.beans.property.SimpleBooleanProperty;
import org.autoid.pose.adapter.camera.FrameGate;
import org.autoid.pose.adapter.camera.FrameSource;

/**
 * Pause and step of the live loop (the classroom's "stop on this frame"): every station source
 * the window opens goes through one {@link FrameGate}; pausing holds the capture, so the live,
 * pipeline and Auto-ID views all stay on the last frame, and a step lets exactly one more through.
 * The paused state survives a change of source.
 */
public final class LiveLoop {
    private final BooleanProperty paused = new SimpleBooleanProperty(this, "paused");
    private volatile FrameGate gate;

    LiveLoop() {
        paused.addListener((o, was, now) -> {
            FrameGate g = gate;
            if (g == null) return;
            if (now) g.pause();
            else g.resume();
        });
    }

    /** Wraps the source the station will read; the previous one is no longer controlled. */
    FrameSource gate(FrameSource source) {
        FrameGate g = new FrameGate(source);
        if (paused.get()) g.pause();
        gate = g;
        return g;
    }

    public BooleanProperty pausedProperty() { return paused; }

    /** One more frame (while paused). */
    public void step() {
        FrameGate g = gate;
        if (g != null) g.step();
    }
}

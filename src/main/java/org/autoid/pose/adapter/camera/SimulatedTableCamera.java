package org.autoid.pose.adapter.camera;

import org.autoid.pose.adapter.image.Jpeg;
import org.autoid.pose.core.geometry.Pose;
import org.autoid.pose.core.sim.GroundTruth;
import org.autoid.pose.core.sim.SceneRenderer;
import org.autoid.pose.core.sim.SceneSpec;
import org.autoid.pose.core.sim.TableScene;
import org.autoid.pose.core.sim.TableScript;
import org.autoid.pose.core.vision.image.RgbU8;

import java.time.Instant;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.function.Consumer;

/**
 * The renderer as a camera on a table with several boxes ({@link TableScene}: the demo {@link TableScript} or boxes placed by hand, issue 13): every
 * grab renders the script at the seconds since the camera started, boxes and hands, and keeps the
 * ground truth per frame per box for the last {@value #TRUTH_HISTORY} frames ({@link #truthOf}).
 */
public final class SimulatedTableCamera implements FrameSource {
    public static final int TRUTH_HISTORY = 512;

    /** One box in one frame: its EPC, whether it is on the table and hidden by a hand, and its truth (null when absent). */
    public record BoxTruth(int index, String epcHex, boolean present, boolean occluded, GroundTruth truth) {}

    /** One frame's truth: the script time and every box. */
    public record FrameTruth(long seq, double scriptTimeS, List<BoxTruth> boxes) {}

    private final SceneSpec base;
    private final TableScene script;
    private final Pacer pacer;
    private final long startNanos = System.nanoTime();
    private final List<Consumer<List<TableScript.BoxState>>> listeners = new CopyOnWriteArrayList<>();
    private final Map<Long, FrameTruth> truths = new LinkedHashMap<>() {
        @Override
        protected boolean removeEldestEntry(Map.Entry<Long, FrameTruth> e) {
            return size() > TRUTH_HISTORY;
        }
    };
    private long seq;
    private volatile boolean closed;

    /** @param base camera and effects (its own box is not drawn); {@code fps} 0 = as fast as it renders */
    public SimulatedTableCamera(SceneSpec base, TableScene script, double fps) {
        this.base = Objects.requireNonNull(base, "base").toBuilder().boxVisible(false).build();
        this.script = Objects.requireNonNull(script, "script");
        this.pacer = new Pacer(fps);
    }

    public TableScene script() {
        return script;
    }

    public SceneSpec baseScene() {
        return base;
    }

    /** Told of the boxes' states of every frame, on the capture thread, before the frame is returned. */
    public void addStateListener(Consumer<List<TableScript.BoxState>> l) {
        listeners.add(l);
    }

    /** Seconds since the camera started: the script's clock. */
    public double seconds() {
        return (System.nanoTime() - startNanos) / 1e9;
    }

    public FrameTruth truthOf(long seq) {
        synchronized (truths) {
            return truths.get(seq);
        }
    }

    @Override
    public String describe() {
        return "simulated table " + base.camera().width() + "x" + base.camera().height()
                + (script instanceof TableScript ? " (" + script.actors().size() + " boxes)" : " (boxes placed by hand)");
    }

    @Override
    public Frame grab() throws FrameSourceException, InterruptedException {
        if (closed) throw new FrameSourceException(FrameSourceException.Kind.CLOSED, describe() + " is closed");
        pacer.awaitNext();
        double t = seconds();
        long s = ++seq;
        long t0 = System.nanoTime();
        Rendered r = render(base.toBuilder().seed(base.seed() * 31 + s).build(), script, t);
        for (Consumer<List<TableScript.BoxState>> l : listeners) l.accept(r.states);
        RgbU8 img = base.jpegQuality() > 0 ? Jpeg.roundTrip(r.image, base.jpegQuality()) : r.image;
        synchronized (truths) {
            truths.put(s, new FrameTruth(s, t, r.boxes));
        }
        long t1 = System.nanoTime();
        return new Frame(img, s, Instant.now(), t1, (t1 - t0) / 1e6);
    }

    /** One frame of a script: image, the boxes' states and truths. */
    public record Rendered(RgbU8 image, List<TableScript.BoxState> states, List<BoxTruth> boxes) {}

    /** Renders the script at {@code t} seconds over {@code base} (whose own box is ignored). Pure; for benches too. */
    public static Rendered render(SceneSpec base, TableScene script, double t) {
        List<TableScript.BoxState> states = script.at(t);
        List<SceneRenderer.Placed> placed = new ArrayList<>();
        List<BoxTruth> boxes = new ArrayList<>();
        SceneSpec noBox = base.toBuilder().boxVisible(false).build();
        for (TableScript.BoxState b : states) {
            TableScript.Actor a = script.actors().get(b.index());
            if (!b.present()) {
                boxes.add(new BoxTruth(b.index(), a.epcHex(), false, false, null));
                continue;
            }
            Pose p = Pose.resting(a.box(), b.side(), b.x(), b.y(), b.yawDeg());
            placed.add(new SceneRenderer.Placed(a.box(), p));
            GroundTruth g = SceneRenderer.groundTruth(base.toBuilder().box(a.box()).pose(p).boxVisible(true).build());
            boxes.add(new BoxTruth(b.index(), a.epcHex(), true, b.occluded(), g));
        }
        RgbU8 img = SceneRenderer.renderSeveral(noBox, placed, script.handsAt(t));
        return new Rendered(img, states, boxes);
    }

    @Override
    public void close() {
        closed = true;
    }
}

package org.autoid.pose.adapter.camera;

import org.autoid.pose.adapter.image.Jpeg;
import org.autoid.pose.core.geometry.Side;
import org.autoid.pose.core.sim.GroundTruth;
import org.autoid.pose.core.sim.RenderedScene;
import org.autoid.pose.core.sim.SceneRenderer;
import org.autoid.pose.core.sim.SceneSpec;
import org.autoid.pose.core.vision.image.RgbU8;

import java.time.Instant;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.function.Consumer;
import java.util.function.DoubleFunction;

/**
 * The renderer as a camera: every grab renders the base scene with the box where it is now. The
 * box is either placed ({@link #setPlacement}) or animated ({@link #setAnimation}: a function of
 * the seconds since the camera started); both setters are thread-safe and take effect at the
 * next frame. Each frame's ground truth is kept for the last {@value #TRUTH_HISTORY} frames
 * ({@link #truthOf}). When the spec has no noise the last image is reused while the box does not
 * move (rendering is deterministic), so a still scene costs nothing.
 */
public final class SimulatedCamera implements FrameSource {
    public static final int TRUTH_HISTORY = 512;

    /** Where the box rests: side up, centre over (x, y) on the table in metres, marker axis at yaw; or off the table. */
    public record Placement(Side side, double x, double y, double yawDeg, boolean present) {
        public Placement {
            Objects.requireNonNull(side, "side");
        }

        public static Placement at(Side side, double x, double y, double yawDeg) {
            return new Placement(side, x, y, yawDeg, true);
        }

        /** No box on the table. */
        public static Placement none() {
            return new Placement(Side.TOP, 0, 0, 0, false);
        }
    }

    private final SceneSpec base;
    private final Pacer pacer;
    private final long startNanos = System.nanoTime();
    private final List<Consumer<Placement>> listeners = new CopyOnWriteArrayList<>();
    private final Map<Long, GroundTruth> truths = new LinkedHashMap<>() {
        @Override
        protected boolean removeEldestEntry(Map.Entry<Long, GroundTruth> e) {
            return size() > TRUTH_HISTORY;
        }
    };
    private volatile Placement placement;
    private volatile DoubleFunction<Placement> animation;
    private volatile Placement cachedFor;
    private RgbU8 cachedImage;
    private volatile java.util.function.UnaryOperator<SceneSpec> effects = java.util.function.UnaryOperator.identity();
    private long seq;
    private volatile boolean closed;

    /**
     * @param base the scene: camera, box, polarity, effects (its pose is replaced by the placement;
     *             {@code jpegQuality > 0} round-trips each frame through JPEG like a real camera)
     * @param fps  frames per second; 0 = as fast as it renders
     */
    public SimulatedCamera(SceneSpec base, double fps, Placement initial) {
        this.base = Objects.requireNonNull(base, "base");
        this.pacer = new Pacer(fps);
        this.placement = Objects.requireNonNull(initial, "initial");
    }

    public SceneSpec baseScene() {
        return base;
    }

    /**
     * Effects applied to the scene of every frame from the next one on (the window's classroom
     * faults: motion blur, a highlight); {@code UnaryOperator.identity()} undoes them. Thread-safe.
     */
    public void setEffects(java.util.function.UnaryOperator<SceneSpec> f) {
        effects = Objects.requireNonNull(f);
        cachedFor = null;
    }

    /** Puts the box somewhere (and stops any animation). Thread-safe. */
    public void setPlacement(Placement p) {
        animation = null;
        placement = Objects.requireNonNull(p);
        notifyPlaced(p);
    }

    /** Moves the box along {@code f(seconds since start)} from the next frame on. Thread-safe. */
    public void setAnimation(DoubleFunction<Placement> f) {
        animation = Objects.requireNonNull(f);
        notifyPlaced(f.apply(seconds()));
    }

    /** Where the box is now (the animation evaluated now, or the last placement). */
    public Placement placementNow() {
        DoubleFunction<Placement> a = animation;
        return a != null ? a.apply(seconds()) : placement;
    }

    /** Told of the placement of every frame (on the capture thread) and of every set (on the caller's). */
    public void addPlacementListener(Consumer<Placement> l) {
        listeners.add(l);
    }

    public void removePlacementListener(Consumer<Placement> l) {
        listeners.remove(l);
    }

    private double seconds() {
        return (System.nanoTime() - startNanos) / 1e9;
    }

    private void notifyPlaced(Placement p) {
        for (Consumer<Placement> l : listeners) l.accept(p);
    }

    /** The ground truth of frame {@code seq}, or null (no box in it, or too old). */
    public GroundTruth truthOf(long seq) {
        synchronized (truths) {
            return truths.get(seq);
        }
    }

    @Override
    public String describe() {
        return "simulated camera " + base.camera().width() + "x" + base.camera().height();
    }

    @Override
    public Frame grab() throws FrameSourceException, InterruptedException {
        if (closed) throw new FrameSourceException(FrameSourceException.Kind.CLOSED, describe() + " is closed");
        pacer.awaitNext();
        Placement p = placementNow();
        notifyPlaced(p);
        long s = ++seq;
        long t0 = System.nanoTime();
        boolean still = base.noiseSigma() == 0 && p.equals(cachedFor);
        RgbU8 img;
        GroundTruth truth;
        if (still) {
            img = cachedImage;
            truth = p.present() ? SceneRenderer.groundTruth(spec(p, s)) : null;
        } else {
            RenderedScene r = SceneRenderer.render(spec(p, s));
            img = base.jpegQuality() > 0 ? Jpeg.roundTrip(r.image(), base.jpegQuality()) : r.image();
            truth = r.truth();
            cachedFor = p;
            cachedImage = img;
        }
        if (truth != null) synchronized (truths) {
            truths.put(s, truth);
        }
        long t1 = System.nanoTime();
        return new Frame(img, s, Instant.now(), t1, (t1 - t0) / 1e6);
    }

    private SceneSpec spec(Placement p, long s) {
        return effects.apply(base.toBuilder().resting(p.side(), p.x(), p.y(), p.yawDeg()).boxVisible(p.present())
                .seed(base.seed() * 31 + s).build());
    }

    @Override
    public void close() {
        closed = true;
    }
}

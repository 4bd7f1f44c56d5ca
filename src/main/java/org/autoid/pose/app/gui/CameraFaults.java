package org.autoid.pose.app.gui;

import org.autoid.pose.core.sim.RealLight;
import org.autoid.pose.core.sim.SceneSpec;

import java.util.Optional;
import java.util.SplittableRandom;
import java.util.function.UnaryOperator;

/**
 * The classroom's camera faults as the simulated camera's scene effect: motion blur, and an
 * overhead lamp's highlight on the glossy carton beyond one end of the marker (issue 12's
 * renderer). The highlight depends only on where the box lies, so it is placed once per
 * placement (fixed seed: the same on every frame of it) rather than on every frame: placing it
 * renders the ground truth and may draw many candidates. Runs on the camera's capture thread.
 */
final class CameraFaults implements UnaryOperator<SceneSpec> {
    /** The blur the camera fault adds: 8 px at 30°, about two modules on the paper's rig at 640×480. */
    static final double BLUR_PX = 8, BLUR_DEG = 30;

    private final boolean blur, lamp;
    /** The scene (its per-frame seed aside) the highlight was placed for, and the highlight (empty: none fits). */
    private SceneSpec placedFor;
    private Optional<SceneSpec.Highlight> placed = Optional.empty();

    CameraFaults(boolean blur, boolean lamp) {
        this.blur = blur;
        this.lamp = lamp;
    }

    @Override
    public SceneSpec apply(SceneSpec spec) {
        var b = spec.toBuilder();
        if (blur) b.motion(BLUR_PX, BLUR_DEG);
        if (lamp && spec.boxVisible()) highlightFor(spec).ifPresent(b::highlight);
        return b.build();
    }

    /** The highlight for this placement: the cached one while only the frame's seed changes. */
    synchronized Optional<SceneSpec.Highlight> highlightFor(SceneSpec spec) {
        SceneSpec key = spec.toBuilder().seed(0).build();
        if (!key.equals(placedFor)) {
            placedFor = key;
            placed = place(spec);
        }
        return placed;
    }

    private static Optional<SceneSpec.Highlight> place(SceneSpec spec) {
        try {
            return Optional.of(RealLight.besideMarker(spec, RealLight.Beside.END, new SplittableRandom(7)));
        } catch (RuntimeException e) {
            // the marker is not in view (or too small for a highlight beside it): nothing to light
            return Optional.empty();
        }
    }
}

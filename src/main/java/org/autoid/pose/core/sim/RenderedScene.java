package org.autoid.pose.core.sim;

import org.autoid.pose.core.vision.image.RgbU8;

import java.util.Optional;

/**
 * A rendered frame and its ground truth. {@code truth} is null exactly when the spec had no box
 * ({@link SceneSpec#boxVisible()} false); {@link #truthIfAny()} is the null-safe view.
 */
public record RenderedScene(RgbU8 image, GroundTruth truth, SceneSpec spec) {
    public Optional<GroundTruth> truthIfAny() { return Optional.ofNullable(truth); }
    public boolean hasBox() { return truth != null; }
}

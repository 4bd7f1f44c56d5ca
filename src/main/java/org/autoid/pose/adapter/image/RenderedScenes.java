package org.autoid.pose.adapter.image;

import org.autoid.pose.core.sim.RenderedScene;
import org.autoid.pose.core.sim.SceneRenderer;
import org.autoid.pose.core.sim.SceneSpec;

/** Renders a spec and applies its {@link SceneSpec#jpegQuality()} here, so the core renderer stays free of ImageIO. */
public final class RenderedScenes {
    private RenderedScenes() {}

    /** The rendered scene, its image round-tripped through JPEG when {@code jpegQuality > 0}; the ground truth is unchanged. */
    public static RenderedScene renderWithJpeg(SceneSpec spec) {
        RenderedScene s = SceneRenderer.render(spec);
        if (spec.jpegQuality() == 0) return s;
        return new RenderedScene(Jpeg.roundTrip(s.image(), spec.jpegQuality()), s.truth(), spec);
    }
}

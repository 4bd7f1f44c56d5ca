package org.autoid.pose.app.gui.calib;

import javafx.scene.image.Image;
import org.autoid.pose.app.gui.view.FxImages;
import org.autoid.pose.core.calib.SheetView;
import org.autoid.pose.core.vision.image.RgbU8;

import java.util.Objects;

/**
 * One view the wizard captured: the frame (never changed after capture), what was detected and
 * identified in it, and where it came from ("live: simulator", "simulated: sheet at …").
 */
public final class CapturedView {
    private final RgbU8 image;
    private final SheetView sheet;
    private final String origin;
    private Image fx; // made on the FX thread when first shown

    public CapturedView(RgbU8 image, SheetView sheet, String origin) {
        this.image = Objects.requireNonNull(image);
        this.sheet = Objects.requireNonNull(sheet);
        this.origin = origin;
    }

    public RgbU8 image() { return image; }
    public SheetView sheet() { return sheet; }
    public String origin() { return origin; }

    /** The frame as a JavaFX image (FX thread; one copy, kept). */
    public Image fxImage() {
        if (fx == null) fx = FxImages.toFx(image, null);
        return fx;
    }
}

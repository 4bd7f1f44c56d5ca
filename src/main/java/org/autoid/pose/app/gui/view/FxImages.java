package org.autoid.pose.app.gui.view;

import javafx.scene.image.Image;
import javafx.scene.image.PixelFormat;
import javafx.scene.image.PixelReader;
import javafx.scene.image.WritableImage;
import org.autoid.pose.core.vision.image.RgbU8;

/** RgbU8 ↔ JavaFX images by bulk pixel transfers. */
public final class FxImages {
    private FxImages() {}

    /** A new image holding the frame (one bulk {@code setPixels}); reuses {@code reuse} if it has the size. */
    public static WritableImage toFx(RgbU8 f, WritableImage reuse) {
        WritableImage img = reuse != null && (int) reuse.getWidth() == f.width && (int) reuse.getHeight() == f.height
                ? reuse : new WritableImage(f.width, f.height);
        img.getPixelWriter().setPixels(0, 0, f.width, f.height, PixelFormat.getByteRgbInstance(), f.data, f.offset, f.stride);
        return img;
    }

    /** The image's pixels as RGB (one bulk {@code getPixels} in BGRA, repacked). */
    public static RgbU8 toRgb(Image img) {
        int w = (int) img.getWidth(), h = (int) img.getHeight();
        byte[] bgra = new byte[w * h * 4];
        PixelReader r = img.getPixelReader();
        r.getPixels(0, 0, w, h, PixelFormat.getByteBgraInstance(), bgra, 0, w * 4);
        RgbU8 out = new RgbU8(w, h);
        for (int y = 0; y < h; y++) {
            int o = out.index(0, y), s = y * w * 4;
            for (int x = 0; x < w; x++, o += 3, s += 4) {
                out.data[o] = bgra[s + 2]; out.data[o + 1] = bgra[s + 1]; out.data[o + 2] = bgra[s];
            }
        }
        return out;
    }
}

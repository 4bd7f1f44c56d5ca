package org.autoid.pose.app.gui.view;

import javafx.scene.canvas.Canvas;
import javafx.scene.canvas.GraphicsContext;
import javafx.scene.image.Image;
import javafx.scene.image.ImageView;
import javafx.scene.layout.Pane;

import java.util.function.BiConsumer;

/**
 * An image fitted into the pane with its ratio kept and centred, and a canvas of the pane's size
 * above it on which a painter draws in image coordinates through the pane's {@link ImageFit}.
 */
public class ImageCanvasPane extends Pane {
    private final ImageView view = new ImageView();
    private final Canvas canvas = new Canvas();
    private BiConsumer<GraphicsContext, ImageFit> painter;
    private ImageFit fit = ImageFit.of(1, 1, 1, 1);

    public ImageCanvasPane() {
        view.setPreserveRatio(false);
        view.setSmooth(false);
        getChildren().addAll(view, canvas);
        setMinSize(0, 0);
        setPrefSize(480, 360);
        getStyleClass().add("image-pane");
    }

    public void setImage(Image img) {
        view.setImage(img);
        requestLayout();
        layoutImage();
        repaint();
    }

    public Image getImage() { return view.getImage(); }

    public void setPainter(BiConsumer<GraphicsContext, ImageFit> p) { painter = p; repaint(); }

    /** The current image → pane transform. */
    public ImageFit fit() { return fit; }

    public ImageView imageView() { return view; }

    public Canvas canvas() { return canvas; }

    @Override
    protected void layoutChildren() {
        layoutImage();
        repaint();
    }

    private void layoutImage() {
        double w = getWidth(), h = getHeight();
        Image img = view.getImage();
        fit = img == null ? ImageFit.of(1, 1, w, h) : ImageFit.of(img.getWidth(), img.getHeight(), w, h);
        view.setFitWidth(fit.width());
        view.setFitHeight(fit.height());
        view.relocate(fit.offsetX(), fit.offsetY());
        view.resize(fit.width(), fit.height());
        if (canvas.getWidth() != w) canvas.setWidth(w);
        if (canvas.getHeight() != h) canvas.setHeight(h);
        canvas.relocate(0, 0);
    }

    /** Redraws the overlay (FX thread). */
    public void repaint() {
        GraphicsContext g = canvas.getGraphicsContext2D();
        g.clearRect(0, 0, canvas.getWidth(), canvas.getHeight());
        if (painter != null && view.getImage() != null) painter.accept(g, fit);
    }
}

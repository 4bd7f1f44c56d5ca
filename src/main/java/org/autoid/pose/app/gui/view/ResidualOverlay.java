package org.autoid.pose.app.gui.view;

import javafx.scene.canvas.GraphicsContext;
import javafx.scene.paint.Color;
import org.autoid.pose.core.calib.CameraCalibrator;

import java.util.List;

/**
 * Draws a calibration's residuals over a view: at every identified corner a line from the
 * detected corner toward where the fitted camera puts it, {@link #EXAGGERATION} times longer than
 * the residual (a good fit's residuals are a tenth of a pixel: invisible at true length). The worst
 * corner of the whole fit gets a ring.
 */
public final class ResidualOverlay {
    /** Residual vectors are drawn this many times their length. */
    public static final double EXAGGERATION = 100;
    public static final Color VECTOR = Color.rgb(255, 190, 0), WORST = Color.rgb(255, 60, 40);

    private ResidualOverlay() {}

    /** Returns the number of residual vectors drawn. {@code worstPx}: the fit's worst corner error, ringed where it occurs. */
    public static int draw(GraphicsContext g, ImageFit fit, List<CameraCalibrator.MarkerResidual> residuals, double worstPx) {
        int n = 0;
        g.setLineWidth(1.5);
        for (CameraCalibrator.MarkerResidual r : residuals) {
            double[] o = r.observed(), p = r.predicted();
            for (int k = 0; k < 4; k++) {
                double ou = o[2 * k], ov = o[2 * k + 1];
                double eu = ou + EXAGGERATION * (p[2 * k] - ou), ev = ov + EXAGGERATION * (p[2 * k + 1] - ov);
                double x = fit.x(ou), y = fit.y(ov);
                g.setStroke(VECTOR);
                g.setFill(VECTOR);
                g.strokeLine(x, y, fit.x(eu), fit.y(ev));
                g.fillOval(x - 2, y - 2, 4, 4);
                if (worstPx > 0 && r.errorPx(k) >= worstPx - 1e-12) {
                    g.setStroke(WORST);
                    g.strokeOval(x - 7, y - 7, 14, 14);
                }
                n++;
            }
        }
        return n;
    }
}

package org.autoid.pose.app.gui.view;

import javafx.scene.canvas.GraphicsContext;
import javafx.scene.paint.Color;
import javafx.scene.text.Font;
import javafx.scene.text.FontWeight;
import org.autoid.pose.core.geometry.Pose;
import org.autoid.pose.core.pose.FrameStatus;
import org.autoid.pose.core.vision.MarkerObservation;

import java.util.Locale;

/** Draws a marker observation and the pose over a fitted camera image. */
public final class MarkerOverlay {
    /** Colour of the outline and the centre cross (tests look for it in snapshots). */
    public static final Color OUTLINE = Color.rgb(255, 0, 255);
    public static final Color AXIS = Color.rgb(0, 200, 255);
    public static final Color BIT_ONE = Color.rgb(40, 220, 60, 0.75), BIT_ZERO = Color.rgb(230, 40, 40, 0.75);

    private MarkerOverlay() {}

    /** Pose label text: x, y, z in mm, yaw in degrees, EPC. */
    public static String poseText(Pose p, String epc) {
        return String.format(Locale.ROOT, "side %d up   x %.1f  y %.1f  z %.1f mm   yaw %.1f°   EPC %s", p.sideUp().number,
                p.centre().x() * 1000, p.centre().y() * 1000, p.centre().z() * 1000, p.yawDeg(), epc == null ? "—" : epc);
    }

    /** Outline, centre cross, axis arrow start → stop cell, five cells by bit, side number. */
    public static void drawMarker(GraphicsContext g, ImageFit fit, MarkerObservation m, boolean chosen) {
        double lw = Math.max(1.5, Math.min(3, fit.scale()));
        double[] k = m.corners();
        // The five read cells (-2..2, 0), each a module square, filled by bit.
        for (int i = 0; i < 5; i++) {
            double cx = -2 + i;
            double[] a = m.toImage(cx - 0.4, -0.4), b = m.toImage(cx + 0.4, -0.4), c = m.toImage(cx + 0.4, 0.4), d = m.toImage(cx - 0.4, 0.4);
            g.setFill(m.bits()[i] == 1 ? BIT_ONE : BIT_ZERO);
            g.fillPolygon(new double[] {fit.x(a[0]), fit.x(b[0]), fit.x(c[0]), fit.x(d[0])},
                    new double[] {fit.y(a[1]), fit.y(b[1]), fit.y(c[1]), fit.y(d[1])}, 4);
        }
        g.setStroke(chosen ? OUTLINE : OUTLINE.deriveColor(0, 1, 1, 0.5));
        g.setLineWidth(lw);
        g.strokePolygon(new double[] {fit.x(k[0]), fit.x(k[2]), fit.x(k[4]), fit.x(k[6])},
                new double[] {fit.y(k[1]), fit.y(k[3]), fit.y(k[5]), fit.y(k[7])}, 4);
        // Axis arrow from the start cell (-2, 0) to the stop cell (2, 0).
        double[] s = m.toImage(-2, 0), e = m.toImage(2, 0);
        arrow(g, fit.x(s[0]), fit.y(s[1]), fit.x(e[0]), fit.y(e[1]), AXIS, lw);
        // Centre cross on top, about one module each way.
        g.setStroke(chosen ? OUTLINE : OUTLINE.deriveColor(0, 1, 1, 0.5));
        g.setLineWidth(lw);
        double r = Math.max(6, m.modulePx() * fit.scale());
        double x = fit.x(m.u()), y = fit.y(m.v());
        g.strokeLine(x - r, y, x + r, y);
        g.strokeLine(x, y - r, x, y + r);
        // Side number beside the marker, outside its long edge (-y side of the reading frame).
        double[] t = m.toImage(0, -2.8);
        g.setFont(Font.font("System", FontWeight.BOLD, Math.max(12, Math.min(28, 2.2 * m.modulePx() * fit.scale()))));
        g.setFill(OUTLINE);
        g.fillText(Integer.toString(m.side()), fit.x(t[0]) - 5, fit.y(t[1]) + 5);
    }

    /** (issue 13) A tag label (short EPC and track) on a dark plate beside the marker's centre, below its long edge. */
    public static void drawTagLabel(GraphicsContext g, ImageFit fit, MarkerObservation m, String text, boolean bound) {
        double[] t = m.toImage(0, 2.8);
        g.setFont(Font.font("System", FontWeight.BOLD, 12));
        double w = 7 * text.length() + 8, x = fit.x(t[0]) - w / 2, y = fit.y(t[1]);
        g.setFill(Color.rgb(0, 0, 0, 0.65));
        g.fillRect(x, y - 13, w, 17);
        g.setFill(bound ? Color.WHITE : Color.rgb(255, 190, 80));
        g.fillText(text, x + 4, y);
    }

    static void arrow(GraphicsContext g, double x0, double y0, double x1, double y1, Color c, double lw) {
        g.setStroke(c);
        g.setFill(c);
        g.setLineWidth(lw);
        g.strokeLine(x0, y0, x1, y1);
        double a = Math.atan2(y1 - y0, x1 - x0), h = 4 + 3 * lw;
        g.fillPolygon(new double[] {x1, x1 - h * Math.cos(a - 0.4), x1 - h * Math.cos(a + 0.4)},
                new double[] {y1, y1 - h * Math.sin(a - 0.4), y1 - h * Math.sin(a + 0.4)}, 3);
    }

    /** Status line drawn in the top-left corner of the image. */
    public static void drawLabel(GraphicsContext g, ImageFit fit, String text, boolean ok) {
        g.setFont(Font.font("System", FontWeight.BOLD, 13));
        double w = Math.min(fit.width(), 7.2 * text.length() + 12);
        g.setFill(Color.rgb(0, 0, 0, 0.6));
        g.fillRect(fit.offsetX(), fit.offsetY(), w, 22);
        g.setFill(ok ? Color.WHITE : Color.rgb(255, 190, 80));
        g.fillText(text, fit.offsetX() + 6, fit.offsetY() + 16);
    }

    public static boolean ok(FrameStatus s) { return s == FrameStatus.OK; }
}

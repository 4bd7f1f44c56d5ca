package org.autoid.pose.app.gui;

import javafx.application.Platform;
import javafx.beans.value.ObservableBooleanValue;
import javafx.fxml.FXML;
import javafx.scene.canvas.GraphicsContext;
import javafx.scene.chart.AreaChart;
import javafx.scene.chart.NumberAxis;
import javafx.scene.chart.XYChart;
import javafx.scene.control.Label;
import javafx.scene.control.TabPane;
import javafx.scene.paint.Color;
import javafx.scene.text.Font;
import org.autoid.pose.app.gui.model.FrameResult;
import org.autoid.pose.app.gui.view.FxImages;
import org.autoid.pose.app.gui.view.ImageCanvasPane;
import org.autoid.pose.app.gui.view.ImageFit;
import org.autoid.pose.app.gui.view.PipelineTrace;
import org.autoid.pose.core.vision.FilledBar;
import org.autoid.pose.core.vision.MarkerObservation;

import java.util.Locale;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.atomic.AtomicBoolean;

/**
 * The teaching view: the paper's pipeline (Figures 4–8) for the current frame. The trace is
 * computed on a worker thread, at most one at a time and only while the view is shown; frames
 * arriving meanwhile are skipped.
 */
public final class PipelineController {
    @FXML private TabPane stages;
    @FXML private ImageCanvasPane lensPane, grayPane, binaryPane, collectionsPane, filledPane, bitsPane;
    @FXML private AreaChart<Number, Number> histogram;
    @FXML private NumberAxis histX, histY;
    @FXML private Label caption;

    private final ExecutorService worker = Executors.newSingleThreadExecutor(r -> {
        Thread t = new Thread(r, "gui-pipeline-trace");
        t.setDaemon(true);
        return t;
    });
    private final PipelineTrace builder = new PipelineTrace();
    private final AtomicBoolean busy = new AtomicBoolean();
    private GuiContext ctx;
    private ObservableBooleanValue active;
    private volatile PipelineTrace.Trace trace;
    private long lastStart;
    private int traces;
    private boolean closed;

    void init(GuiContext ctx, ObservableBooleanValue active) {
        this.ctx = ctx;
        this.active = active;
        ctx.model().frameResultProperty().addListener((o, a, fr) -> maybeTrace(fr));
        active.addListener((o, a, on) -> { if (on) maybeTrace(ctx.model().getFrameResult()); });
        filledPane.setPainter(this::paintBar);
        bitsPane.setPainter(this::paintBits);
        binaryPane.setPainter((g, f) -> { });
    }

    /** The window is closing: no more traces (frames already queued for the FX thread may still arrive). */
    void close() { closed = true; worker.shutdownNow(); }

    public TabPane stages() { return stages; }
    public int tracesShown() { return traces; }
    public PipelineTrace.Trace trace() { return trace; }

    private void maybeTrace(FrameResult fr) {
        if (closed || fr == null || !active.get()) return;
        long now = System.nanoTime();
        if (now - lastStart < 200_000_000L || !busy.compareAndSet(false, true)) return;
        lastStart = now;
        worker.execute(() -> {
            try {
                PipelineTrace.Trace t = builder.build(fr);
                Platform.runLater(() -> { busy.set(false); show(t); });
            } catch (RuntimeException e) {
                Platform.runLater(() -> { busy.set(false); caption.setText("pipeline: " + e.getMessage()); });
            }
        });
    }

    private void show(PipelineTrace.Trace t) {
        trace = t;
        if (t.lensCorrected() != null) lensPane.setImage(FxImages.toFx(t.lensCorrected(), null));
        grayPane.setImage(FxImages.toFx(t.gray(), null));
        binaryPane.setImage(FxImages.toFx(t.binary(), null));
        collectionsPane.setImage(FxImages.toFx(t.collections(), null));
        filledPane.setImage(FxImages.toFx(t.filled(), null));
        bitsPane.setImage(FxImages.toFx(t.gray(), null));
        showHistogram(t);
        var th = t.threshold();
        StringBuilder sb = new StringBuilder();
        sb.append(String.format(Locale.ROOT, "Figures 4–8: threshold %d (%s%s), %s foreground; %d collections", th.value(), th.method().name().toLowerCase(Locale.ROOT),
                th.peakLow() >= 0 ? ", peaks " + th.peakLow() + " and " + th.peakHigh() : "", t.light() ? "light" : "dark", t.collectionCount()));
        if (t.local()) sb.append("; local (tile) thresholds used for binary and collections");
        if (t.bar() != null) sb.append(String.format(Locale.ROOT, "; bar centre (%.1f, %.1f) px, axis %.1f°, %.1f × %.1f px, %d holes filled",
                t.bar().cx(), t.bar().cy(), Math.toDegrees(t.bar().theta()), t.bar().length(), t.bar().width(), t.bar().holes()));
        if (t.marker() != null) sb.append("; bits ").append(bits(t.marker())).append(" → side ").append(t.marker().side());
        else sb.append("; no marker in this frame");
        caption.setText(sb.toString());
        traces++;
    }

    static String bits(MarkerObservation m) {
        StringBuilder b = new StringBuilder();
        for (int v : m.bits()) b.append(v);
        return b.toString();
    }

    private void showHistogram(PipelineTrace.Trace t) {
        int[] h = t.histogram();
        int max = 1;
        for (int v : h) max = Math.max(max, v);
        XYChart.Series<Number, Number> hs = new XYChart.Series<>();
        hs.setName("pixels per gray level");
        for (int i = 0; i < 256; i++) hs.getData().add(new XYChart.Data<>(i, h[i]));
        var th = t.threshold();
        XYChart.Series<Number, Number> p1 = vertical("peak", th.peakLow(), max), p2 = vertical("peak", th.peakHigh(), max);
        XYChart.Series<Number, Number> ts = vertical("threshold " + th.value(), th.value(), max);
        histogram.getData().setAll(java.util.List.of(hs, p1, p2, ts));
    }

    private static XYChart.Series<Number, Number> vertical(String name, int x, int max) {
        XYChart.Series<Number, Number> s = new XYChart.Series<>();
        s.setName(x >= 0 ? name + (name.startsWith("peak") ? " " + x : "") : name + " (none: Otsu)");
        if (x >= 0) { s.getData().add(new XYChart.Data<>(x, 0)); s.getData().add(new XYChart.Data<>(x, max)); }
        return s;
    }

    private void paintBar(GraphicsContext g, ImageFit fit) {
        PipelineTrace.Trace t = trace;
        if (t == null || t.bar() == null) return;
        FilledBar b = t.bar();
        double c = Math.cos(b.theta()), s = Math.sin(b.theta()), hl = b.length() / 2, hw = b.width() / 2;
        double[] xs = new double[4], ys = new double[4];
        double[][] k = {{-hl, -hw}, {hl, -hw}, {hl, hw}, {-hl, hw}};
        for (int i = 0; i < 4; i++) { xs[i] = fit.x(b.cx() + k[i][0] * c - k[i][1] * s); ys[i] = fit.y(b.cy() + k[i][0] * s + k[i][1] * c); }
        g.setStroke(Color.rgb(255, 0, 255));
        g.setLineWidth(2);
        g.strokePolygon(xs, ys, 4);
        g.setStroke(Color.rgb(0, 200, 255));
        g.strokeLine(fit.x(b.cx() - hl * 1.3 * c), fit.y(b.cy() - hl * 1.3 * s), fit.x(b.cx() + hl * 1.3 * c), fit.y(b.cy() + hl * 1.3 * s));
        g.setStroke(Color.rgb(255, 220, 0));
        double x = fit.x(b.cx()), y = fit.y(b.cy());
        g.strokeLine(x - 8, y, x + 8, y);
        g.strokeLine(x, y - 8, x, y + 8);
        g.setFill(Color.rgb(255, 220, 0));
        g.setFont(Font.font(12));
        g.fillText(String.format(Locale.ROOT, "centre (%.1f, %.1f)  θ %.1f°", b.cx(), b.cy(), Math.toDegrees(b.theta())), x + 10, y - 10);
    }

    private void paintBits(GraphicsContext g, ImageFit fit) {
        PipelineTrace.Trace t = trace;
        if (t == null || t.marker() == null) return;
        MarkerObservation m = t.marker();
        g.setFont(Font.font(13));
        for (int i = 0; i < 5; i++) {
            for (int sy = -1; sy <= 1; sy++) for (int sx = -1; sx <= 1; sx++) {
                double[] p = m.toImage(-2 + i + 0.25 * sx, 0.25 * sy);
                g.setFill(m.bits()[i] == 1 ? Color.rgb(40, 220, 60) : Color.rgb(230, 40, 40));
                g.fillOval(fit.x(p[0]) - 2, fit.y(p[1]) - 2, 4, 4);
            }
            double[] q = m.toImage(-2 + i, -2.2);
            g.setFill(Color.YELLOW);
            g.fillText(Integer.toString(m.bits()[i]), fit.x(q[0]) - 4, fit.y(q[1]) + 4);
        }
        double[] q = m.toImage(0, 2.8);
        g.fillText("side " + m.side(), fit.x(q[0]) - 18, fit.y(q[1]) + 4);
    }
}

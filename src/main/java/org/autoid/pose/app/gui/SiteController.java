package org.autoid.pose.app.gui;

import javafx.application.Platform;
import javafx.fxml.FXML;
import javafx.scene.canvas.Canvas;
import javafx.scene.canvas.GraphicsContext;
import javafx.scene.control.Button;
import javafx.scene.control.Label;
import javafx.scene.control.ListView;
import javafx.scene.control.TextField;
import javafx.scene.layout.Pane;
import javafx.scene.paint.Color;
import org.autoid.pose.adapter.mqtt.EmbeddedBroker;
import org.autoid.pose.adapter.mqtt.MqttCredentials;
import org.autoid.pose.adapter.mqtt.MqttLink;
import org.autoid.pose.adapter.mqtt.MqttUrl;
import org.autoid.pose.adapter.mqtt.SeqFile;
import org.autoid.pose.core.site.SiteLayout;
import org.autoid.pose.core.site.SitePose;
import org.autoid.pose.core.site.SiteTransform;
import org.autoid.pose.site.SiteAggregator;
import org.autoid.pose.site.SiteListener;
import org.autoid.pose.site.SimulatedSite;
import org.autoid.pose.site.StationLink;
import org.autoid.pose.station.AntennaField;

import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Instant;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.atomic.AtomicBoolean;

/**
 * The Site tab (docs/site.md): the floor plan of the site's stations (tables, reader fields,
 * online/offline) and every box with its EPC and last site pose, live from the broker through a
 * {@link SiteAggregator}. An empty broker field runs the demo: the embedded broker and four
 * simulated stations. Connecting and disconnecting run off the FX thread; aggregator updates
 * reach the FX thread as at most one pending redraw.
 */
public final class SiteController {
    static final int DEMO_STATIONS = 4;

    @FXML private TextField brokerField, siteField;
    @FXML private Button connectButton;
    @FXML private Label stateLabel, stationsLabel;
    @FXML private Pane planPane;
    @FXML private Canvas plan;
    @FXML private ListView<String> boxesList;

    private final ExecutorService worker = Executors.newSingleThreadExecutor(r -> {
        Thread t = new Thread(r, "gui-site");
        t.setDaemon(true);
        return t;
    });
    private final AtomicBoolean redrawPending = new AtomicBoolean();
    private volatile SiteAggregator aggregator;
    private EmbeddedBroker embedded;
    private SimulatedSite demo;

    @FXML
    private void initialize() {
        plan.widthProperty().bind(planPane.widthProperty());
        plan.heightProperty().bind(planPane.heightProperty());
        plan.widthProperty().addListener(o -> redraw());
        plan.heightProperty().addListener(o -> redraw());
    }

    void init(GuiContext ctx) {
        // nothing from the table's context: the site is its own source
    }

    @FXML
    private void onConnect() {
        if (aggregator != null) {
            disconnect();
            return;
        }
        String broker = brokerField.getText() == null ? "" : brokerField.getText().strip();
        String site = siteField.getText() == null || siteField.getText().isBlank() ? "site" : siteField.getText().strip();
        connectButton.setDisable(true);
        stateLabel.setText("connecting…");
        worker.execute(() -> {
            try {
                connect(broker, site);
                Platform.runLater(() -> {
                    connectButton.setText("Disconnect");
                    connectButton.setDisable(false);
                    stateLabel.setText(broker.isEmpty() ? "demo: embedded broker, " + DEMO_STATIONS + " simulated stations" : "subscribed to " + broker);
                });
            } catch (Exception e) {
                stopAll();
                Platform.runLater(() -> {
                    connectButton.setDisable(false);
                    stateLabel.setText("cannot connect: " + e.getMessage());
                });
            }
        });
    }

    private void connect(String broker, String site) throws Exception {
        MqttUrl url;
        MqttLink.Version version = MqttLink.Version.V5;
        MqttCredentials cred = MqttCredentials.fromEnvironment(System.getenv()).orElse(null);
        if (broker.isEmpty()) {
            embedded = EmbeddedBroker.start();
            url = embedded.url();
            version = MqttLink.Version.V3;
        } else {
            url = MqttUrl.parse(broker);
        }
        SiteAggregator a = new SiteAggregator(new SiteAggregator.Config(url, cred, version, site, "pose-gui-" + site + "-"
                + Long.toString(System.nanoTime(), 36), 100, false, null, 0), line -> {});
        a.addListener(new SiteListener() {
            @Override public void objectUpdated(SitePose pose) { redraw(); }
            @Override public void stationState(String station, String state, Instant time, long overflowed) { redraw(); }
        });
        a.start();
        aggregator = a;
        if (broker.isEmpty()) {
            Path state = Files.createTempDirectory("pose-gui-site");
            SiteLayout layout = SimulatedSite.layout(DEMO_STATIONS);
            List<StationLink> links = new ArrayList<>();
            for (SiteLayout.StationSpot s : layout.stations()) {
                links.add(new StationLink(new StationLink.Config(url, null, version, site, s.id(), s.pose(), StationLink.DEFAULT_QUEUE,
                        SeqFile.open(state.resolve(s.id() + ".seq"), 1024), null, null, 0), line -> {}));
            }
            demo = new SimulatedSite(layout, links, DEMO_STATIONS / 2 + 1, 0.2, 10);
            demo.start();
        }
    }

    private void disconnect() {
        connectButton.setDisable(true);
        worker.execute(() -> {
            stopAll();
            Platform.runLater(() -> {
                connectButton.setText("Connect");
                connectButton.setDisable(false);
                stateLabel.setText("disconnected");
            });
        });
    }

    private void stopAll() {
        if (demo != null) demo.close();
        demo = null;
        SiteAggregator a = aggregator;
        aggregator = null;
        if (a != null) a.close();
        if (embedded != null) embedded.close();
        embedded = null;
    }

    /** Called from any thread: at most one redraw pending on the FX thread. */
    private void redraw() {
        if (!redrawPending.compareAndSet(false, true)) return;
        Platform.runLater(() -> {
            redrawPending.set(false);
            draw();
        });
    }

    private void draw() {
        SiteAggregator a = aggregator;
        Map<String, SiteAggregator.StationState> st = a == null ? Map.of() : a.stations();
        Map<String, SitePose> objects = a == null ? Map.of() : a.objects();
        long online = st.values().stream().filter(SiteAggregator.StationState::online).count();
        stationsLabel.setText(String.format(Locale.ROOT, "Stations: %d online, %d offline; boxes: %d", online, st.size() - online, objects.size()));
        List<String> rows = new ArrayList<>();
        objects.values().stream().sorted(Comparator.comparing(SitePose::epc)).forEach(p -> rows.add(String.format(Locale.ROOT,
                "%s  x %.3f  y %.3f m  yaw %.1f°  side %d  (%s)", p.epc(), p.x(), p.y(), p.yawDeg(), p.sideUp(), String.join(",", p.seenBy()))));
        boxesList.getItems().setAll(rows);

        GraphicsContext g = plan.getGraphicsContext2D();
        double w = plan.getWidth(), h = plan.getHeight();
        g.clearRect(0, 0, w, h);
        if (st.isEmpty() && objects.isEmpty()) return;
        // bounds of fields and boxes, site metres
        double minX = Double.MAX_VALUE, minY = Double.MAX_VALUE, maxX = -Double.MAX_VALUE, maxY = -Double.MAX_VALUE;
        AntennaField f = AntennaField.DEFAULT;
        for (SiteAggregator.StationState s : st.values()) {
            if (s.pose() == null) continue;
            double[] c = s.pose().toSite(f.x(), f.y());
            minX = Math.min(minX, c[0] - f.radius()); maxX = Math.max(maxX, c[0] + f.radius());
            minY = Math.min(minY, c[1] - f.radius()); maxY = Math.max(maxY, c[1] + f.radius());
        }
        for (SitePose p : objects.values()) {
            minX = Math.min(minX, p.x() - 0.06); maxX = Math.max(maxX, p.x() + 0.06);
            minY = Math.min(minY, p.y() - 0.06); maxY = Math.max(maxY, p.y() + 0.06);
        }
        if (minX > maxX) return;
        double scale = Math.min((w - 20) / Math.max(maxX - minX, 1e-3), (h - 20) / Math.max(maxY - minY, 1e-3));
        double ox = 10 - minX * scale, oy = h - 10 + minY * scale; // site y up, screen y down
        for (SiteAggregator.StationState s : st.values()) {
            if (s.pose() == null) continue;
            SiteTransform t = s.pose();
            double[] c = t.toSite(f.x(), f.y());
            double r = f.radius() * scale;
            g.setFill(s.online() ? Color.rgb(60, 160, 90, 0.25) : Color.rgb(150, 150, 150, 0.25));
            g.setStroke(s.online() ? Color.rgb(40, 120, 60) : Color.GRAY);
            g.fillOval(ox + c[0] * scale - r, oy - c[1] * scale - r, 2 * r, 2 * r);
            g.strokeOval(ox + c[0] * scale - r, oy - c[1] * scale - r, 2 * r, 2 * r);
            g.setFill(s.online() ? Color.rgb(40, 120, 60) : Color.GRAY);
            g.fillText(s.station() + (s.online() ? "" : " (offline)"), ox + c[0] * scale - r + 2, oy - c[1] * scale - r + 12);
        }
        g.setFill(Color.rgb(190, 120, 40));
        g.setStroke(Color.rgb(120, 70, 20));
        for (SitePose p : objects.values()) {
            double a2 = Math.toRadians(p.yawDeg()), hl = 0.05 * scale, hw = 0.025 * scale;
            double cx = ox + p.x() * scale, cy = oy - p.y() * scale, c = Math.cos(a2), sn = Math.sin(a2);
            double[] xs = new double[4], ys = new double[4];
            double[][] k = {{hl, hw}, {-hl, hw}, {-hl, -hw}, {hl, -hw}};
            for (int i = 0; i < 4; i++) {
                xs[i] = cx + c * k[i][0] - sn * k[i][1];
                ys[i] = cy - (sn * k[i][0] + c * k[i][1]);
            }
            g.fillPolygon(xs, ys, 4);
            g.strokePolygon(xs, ys, 4);
            String epc = p.epc();
            g.fillText(epc.substring(epc.lastIndexOf('.') + 1), cx + hl + 2, cy);
        }
    }

    /** Stops the demo and the aggregator (the window is closing). */
    void close() {
        if (worker.isShutdown()) return; // the window and the stage both close it
        worker.execute(this::stopAll);
        worker.shutdown();
    }

    // for tests
    public Button connectButton() { return connectButton; }
    public TextField brokerField() { return brokerField; }
    public ListView<String> boxesList() { return boxesList; }
    public Label stationsLabel() { return stationsLabel; }
    public SiteAggregator aggregator() { return aggregator; }
}

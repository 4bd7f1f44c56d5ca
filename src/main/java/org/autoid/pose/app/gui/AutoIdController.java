package org.autoid.pose.app.gui;

import javafx.application.Platform;
import javafx.beans.property.ReadOnlyObjectProperty;
import javafx.beans.property.ReadOnlyObjectWrapper;
import javafx.collections.ListChangeListener;
import javafx.fxml.FXML;
import javafx.scene.Node;
import javafx.scene.control.ComboBox;
import javafx.scene.control.Label;
import javafx.scene.control.Tooltip;
import javafx.scene.layout.FlowPane;
import javafx.scene.layout.GridPane;
import javafx.scene.layout.VBox;
import org.autoid.pose.core.autoid.Epc;
import org.autoid.pose.core.autoid.EpcBitLayout;
import org.autoid.pose.core.autoid.NaptrRecord;
import org.autoid.pose.core.autoid.NaptrSelection;
import org.autoid.pose.station.AutoIdChain;
import org.autoid.pose.station.AutoIdChain.Outcome;
import org.autoid.pose.station.AutoIdChain.Step;
import org.autoid.pose.station.AutoIdChain.StepName;
import org.autoid.pose.station.AutoIdChain.Trace;
import org.autoid.pose.station.Station;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Optional;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.atomic.AtomicLong;

/**
 * The Auto-ID tab: the paper's §5.2 for the selected tag, step by step ({@link AutoIdChain}) —
 * the reader's reply, the 96 bits by their Tag Data Standard fields, the pure-identity URI, the
 * ONS query name, the NAPTR records and which one was taken and why, the PML URL, the PML
 * document with the elements read highlighted, the dimensions and module. A failed step is red
 * with its reason and the steps after it are greyed. The chain runs on one worker thread, again
 * when the reader's field, the selected tag, the source or a classroom fault changes.
 */
public final class AutoIdController {
    static final String NO_TAG = "no tag in the reader's field: the chain starts when the reader reads one";

    @FXML private ComboBox<String> tagChoice;
    @FXML private Label stateLabel;
    @FXML private VBox steps;

    private GuiContext ctx;
    private final ReadOnlyObjectWrapper<Trace> trace = new ReadOnlyObjectWrapper<>(this, "trace");
    private final Map<StepName, VBox> stepBoxes = new LinkedHashMap<>();
    private final AtomicLong generation = new AtomicLong();
    private boolean updating;
    private javafx.collections.ObservableList<String> field;
    private final ExecutorService worker = Executors.newSingleThreadExecutor(r -> {
        Thread t = new Thread(r, "gui-autoid-chain");
        t.setDaemon(true);
        return t;
    });

    void init(GuiContext ctx) {
        this.ctx = ctx;
        // The model hands out an unmodifiable view that listens weakly to the real list: keep it.
        field = ctx.model().readerField();
        field.addListener((ListChangeListener<String>) c -> fieldChanged());
        tagChoice.valueProperty().addListener((o, a, b) -> { if (!updating) run(); });
        ctx.autoIdChangedProperty().addListener((o, a, b) -> run());
        fieldChanged();
    }

    /** The trace on show (null while no tag is in the field). */
    public ReadOnlyObjectProperty<Trace> traceProperty() { return trace.getReadOnlyProperty(); }
    public Trace trace() { return trace.get(); }
    public Label stateLabel() { return stateLabel; }
    public ComboBox<String> tagChoice() { return tagChoice; }
    /** The box showing a step (style classes {@code step-ok}, {@code step-failed}, {@code step-skipped}). */
    public VBox stepBox(StepName n) { return stepBoxes.get(n); }

    void close() { worker.shutdownNow(); }

    @FXML private void onRunAgain() { run(); }

    private void fieldChanged() {
        List<String> hex = new ArrayList<>();
        for (String s : field) hex.add(toHex(s));
        String keep = tagChoice.getValue();
        // Replacing the items may clear the value: set it again, and run the chain once for the lot.
        updating = true;
        try {
            tagChoice.getItems().setAll(hex);
            tagChoice.setValue(hex.isEmpty() ? null : keep != null && hex.contains(keep) ? keep : hex.get(0));
        } finally {
            updating = false;
        }
        run();
    }

    /** The field lists pure URIs, or the hex of an EPC the station does not decode. */
    private static String toHex(String shown) {
        try {
            return Epc.parse(shown).toHex();
        } catch (RuntimeException e) {
            return shown;
        }
    }

    private void run() {
        String epcHex = tagChoice.getValue();
        long gen = generation.incrementAndGet();
        Station st = ctx.station();
        if (epcHex == null || st == null) {
            trace.set(null);
            stepBoxes.clear();
            steps.getChildren().clear();
            stateLabel.setText(st == null ? "the Auto-ID chain needs a station source (not the renderer only)" : NO_TAG);
            return;
        }
        stateLabel.setText("looking up " + epcHex + " …");
        var cfg = st.config();
        AutoIdChain chain = new AutoIdChain(ctx.faults().ons(cfg.ons()), ctx.faults().pml(cfg.pml()));
        Optional<String> reply = cfg.reader().lastReply().map(r -> r + "\n(reader " + st.readerStatus() + ")");
        worker.execute(() -> {
            Trace t = chain.run(epcHex, reply);
            Platform.runLater(() -> {
                if (generation.get() == gen) show(t);
            });
        });
    }

    private void show(Trace t) {
        trace.set(t);
        stepBoxes.clear();
        steps.getChildren().clear();
        int i = 1;
        for (Step s : t.steps()) {
            VBox box = new VBox(2);
            box.getStyleClass().addAll("autoid-step", "step-" + s.outcome().name().toLowerCase(Locale.ROOT));
            String time = s.outcome() == Outcome.SKIPPED ? "not reached" : String.format(Locale.ROOT, "%.1f ms", s.millis());
            Label title = new Label(i++ + ". " + s.name().title + "  —  " + outcomeWord(s.outcome()) + "  (" + time + ")");
            title.getStyleClass().add("step-title");
            box.getChildren().add(title);
            if (!s.text().isEmpty()) {
                Label text = new Label(s.text());
                text.getStyleClass().add("step-text");
                text.setWrapText(true);
                box.getChildren().add(text);
            }
            if (s.outcome() == Outcome.OK) detail(t, s.name()).ifPresent(box.getChildren()::add);
            if (s.name() == StepName.PML_DOCUMENT && s.outcome() == Outcome.FAILED && t.pmlText() != null) box.getChildren().add(pml(t));
            if (s.name() == StepName.NAPTR && t.ons() != null && !t.ons().records().isEmpty() && s.outcome() == Outcome.FAILED)
                box.getChildren().add(naptr(t.ons().records()));
            stepBoxes.put(s.name(), box);
            steps.getChildren().add(box);
        }
        stateLabel.setText(t.failure().map(f -> "stopped at: " + f.name().title).orElse("complete: " + t.epcHex()));
    }

    private static String outcomeWord(Outcome o) {
        return switch (o) {
            case OK -> "ok";
            case FAILED -> "FAILED";
            case SKIPPED -> "skipped";
        };
    }

    private Optional<Node> detail(Trace t, StepName n) {
        return switch (n) {
            case BITS -> Optional.of(bits(t.bits()));
            case NAPTR -> Optional.of(naptr(t.ons().records()));
            case PML_DOCUMENT -> Optional.of(pml(t));
            default -> Optional.empty();
        };
    }

    /** The 96 bits as one row of coloured fields, and a legend: name, bits, value. */
    private static Node bits(List<EpcBitLayout.Field> fields) {
        FlowPane row = new FlowPane(0, 2);
        GridPane legend = new GridPane();
        legend.setHgap(10);
        int i = 0;
        for (EpcBitLayout.Field f : fields) {
            String style = "bits-field-" + (i % 6);
            Label b = new Label(f.bits());
            b.getStyleClass().addAll("bits-field", style);
            b.setTooltip(new Tooltip(f.name() + " (" + f.length() + " bits): " + f.value()));
            row.getChildren().add(b);
            Label name = new Label(f.name());
            name.getStyleClass().addAll("bits-field", style);
            legend.addRow(i, name, new Label("bits " + f.offset() + "–" + (f.offset() + f.length() - 1) + " (" + f.length() + ")"),
                    value(f.value()));
            i++;
        }
        return new VBox(4, row, legend);
    }

    private static Label value(String v) {
        Label l = new Label(v);
        l.getStyleClass().add("bits-value");
        l.setMinWidth(javafx.scene.layout.Region.USE_PREF_SIZE);
        return l;
    }

    /** A long cell (a regexp, a verdict) wraps rather than being cut. */
    private static Label wrapping(String v, double width) {
        Label l = new Label(v);
        l.getStyleClass().add("bits-value");
        l.setWrapText(true);
        l.setMaxWidth(width);
        l.setMinHeight(javafx.scene.layout.Region.USE_PREF_SIZE);
        return l;
    }

    private static Node naptr(List<NaptrSelection.Verdict> records) {
        GridPane g = new GridPane();
        g.setHgap(10);
        g.addRow(0, head("order"), head("pref"), head("flags"), head("service"), head("regexp"), head("verdict"));
        int row = 1;
        for (NaptrSelection.Verdict v : records) {
            NaptrRecord r = v.record();
            Label verdict = wrapping(v.reason(), 260);
            if (v.rank() == 1) verdict.getStyleClass().add("naptr-taken");
            g.addRow(row++, value(Integer.toString(r.order())), value(Integer.toString(r.preference())), value(r.flags()),
                    value(r.service()), wrapping(r.regexp(), 240), verdict);
        }
        return g;
    }

    private static Label head(String s) {
        Label l = new Label(s);
        l.getStyleClass().add("strong");
        l.setMinWidth(javafx.scene.layout.Region.USE_PREF_SIZE);
        return l;
    }

    /** The PML, a line each; lines holding an element the dimensions were read from are highlighted. */
    private static Node pml(Trace t) {
        VBox lines = new VBox();
        for (String line : t.pmlText().split("\\R")) {
            Label l = new Label(line);
            l.getStyleClass().add("pml-line");
            for (String read : t.pmlRead()) {
                if (line.matches("(?i).*LABEL\\s*=\\s*\"" + read + "\".*")) l.getStyleClass().add("pml-read");
            }
            lines.getChildren().add(l);
        }
        return lines;
    }
}

package org.autoid.pose.app.gui;

import javafx.beans.property.BooleanProperty;
import javafx.beans.property.ReadOnlyBooleanProperty;
import javafx.beans.property.ReadOnlyBooleanWrapper;
import javafx.beans.property.SimpleBooleanProperty;
import org.autoid.pose.adapter.ons.OnsAnswer;
import org.autoid.pose.adapter.ons.OnsNoMatchingRecordException;
import org.autoid.pose.adapter.ons.OnsResolver;
import org.autoid.pose.adapter.pml.PmlClient;
import org.autoid.pose.adapter.reader.sim.SimTag;
import org.autoid.pose.core.autoid.Epc;
import org.autoid.pose.core.autoid.OnsName;
import org.autoid.pose.station.SimulatedStation;

import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.net.URI;
import java.util.List;
import java.util.Optional;
import java.util.concurrent.CompletableFuture;
import java.util.function.Function;
import java.util.function.UnaryOperator;

/**
 * The classroom's faults (docs/teaching.md), each a switch that is undone by switching it off:
 * on the simulated station's reader (tag out of the field, replies dropped, replies garbled),
 * on the Auto-ID chain's lookups (ONS answers nothing, the PML server serves a broken document)
 * and on the simulated camera (motion blur, a lamp's highlight). Reader and camera faults act on the running station,
 * so every view shows how the station handles them; ONS and PML faults act on the Auto-ID tab's
 * chain (the station's own lookup is cached per product class, as a real one would be).
 * FX thread for the properties; the devices they act on are thread-safe.
 */
public final class ClassroomFaults {
    /** A PML document without its Height (what "broken PML" serves). */
    static final String BROKEN_PML = "autoid/broken-box.pml";

    private final BooleanProperty tagOut = new SimpleBooleanProperty(this, "tagOut");
    private final BooleanProperty dropReplies = new SimpleBooleanProperty(this, "dropReplies");
    private final BooleanProperty garbleReplies = new SimpleBooleanProperty(this, "garbleReplies");
    private final BooleanProperty onsSilent = new SimpleBooleanProperty(this, "onsSilent");
    private final BooleanProperty brokenPml = new SimpleBooleanProperty(this, "brokenPml");
    private final BooleanProperty motionBlur = new SimpleBooleanProperty(this, "motionBlur");
    private final BooleanProperty highlight = new SimpleBooleanProperty(this, "highlight");
    private final ReadOnlyBooleanWrapper available = new ReadOnlyBooleanWrapper(this, "available");
    private final Runnable changed;
    private SimulatedStation station;

    /** @param changed told after any switch changes (the Auto-ID tab runs its chain again) */
    ClassroomFaults(Runnable changed) {
        this.changed = changed;
        for (BooleanProperty p : List.of(tagOut, dropReplies, garbleReplies, motionBlur, highlight)) p.addListener((o, a, b) -> applyDevices());
        for (BooleanProperty p : List.of(tagOut, dropReplies, garbleReplies, onsSilent, brokenPml, motionBlur, highlight))
            p.addListener((o, a, b) -> this.changed.run());
    }

    public BooleanProperty tagOutProperty() { return tagOut; }
    public BooleanProperty dropRepliesProperty() { return dropReplies; }
    public BooleanProperty garbleRepliesProperty() { return garbleReplies; }
    public BooleanProperty onsSilentProperty() { return onsSilent; }
    public BooleanProperty brokenPmlProperty() { return brokenPml; }
    public BooleanProperty motionBlurProperty() { return motionBlur; }
    public BooleanProperty highlightProperty() { return highlight; }
    /** Reader and camera faults need the simulated station. */
    public ReadOnlyBooleanProperty availableProperty() { return available.getReadOnlyProperty(); }

    /** The simulated station now running (null for other sources); the switches that are on apply to it at once. */
    void attach(SimulatedStation s) {
        station = s;
        available.set(s != null);
        applyDevices();
    }

    /** Switches every fault off. */
    public void clearAll() {
        for (BooleanProperty p : List.of(tagOut, dropReplies, garbleReplies, onsSilent, brokenPml, motionBlur, highlight)) p.set(false);
    }

    private void applyDevices() {
        SimulatedStation s = station;
        if (s == null) return;
        var plan = s.simulator().faults().clear();
        // Every reply dropped: the reader times out, the field empties after the poller's misses.
        if (dropReplies.get()) plan.dropEvery(1);
        // Every second reply garbled: the driver discards it with a clear line; the good ones still count.
        if (garbleReplies.get()) plan.corruptEvery(2);
        if (tagOut.get()) s.simulator().clearTags();
        else if (s.tagInField() && s.simulator().field().all().isEmpty()) s.simulator().setTags(List.of(SimTag.of(s.epcHex(), 1)));
        boolean blur = motionBlur.get(), lamp = highlight.get();
        s.camera().setEffects(blur || lamp ? new CameraFaults(blur, lamp) : UnaryOperator.identity());
    }

    /** The ONS as the chain sees it: the station's resolver, or one that answers nothing. */
    OnsResolver ons(OnsResolver real) {
        return new OnsResolver() {
            @Override
            public CompletableFuture<List<URI>> resolveAsync(Epc epc, String service) {
                if (!onsSilent.get()) return real.resolveAsync(epc, service);
                OnsAnswer a = explain(epc, service);
                return CompletableFuture.failedFuture(a.failure().orElseThrow());
            }

            @Override
            public OnsAnswer explain(Epc epc, String service) {
                if (!onsSilent.get()) return real.explain(epc, service);
                OnsAnswer shape = real.explain(epc, service);
                String domain = shape.domain() != null ? shape.domain() : OnsName.of(epc, OnsName.DEFAULT_ROOT);
                return new OnsAnswer(domain, shape.source() + " (classroom fault: answers nothing)", List.of(), List.of(),
                        Optional.of(new OnsNoMatchingRecordException(epc, domain, "no NAPTR record in the answer (0 records)", null)));
            }
        };
    }

    /** The PML server as the chain sees it: the station's client, or one serving a document without its Height. */
    Function<URI, byte[]> pml(PmlClient real) {
        return uri -> brokenPml.get() ? brokenDocument() : real.fetch(uri);
    }

    private static byte[] brokenDocument() {
        try (InputStream in = ClassroomFaults.class.getClassLoader().getResourceAsStream(BROKEN_PML)) {
            if (in == null) throw new IllegalStateException("missing resource " + BROKEN_PML);
            return in.readAllBytes();
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }
}

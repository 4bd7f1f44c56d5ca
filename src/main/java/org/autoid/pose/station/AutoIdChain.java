package org.autoid.pose.station;

import org.autoid.pose.adapter.ons.OnsAnswer;
import org.autoid.pose.adapter.ons.OnsResolver;
import org.autoid.pose.adapter.pml.PmlParser;
import org.autoid.pose.adapter.pml.PmlText;
import org.autoid.pose.core.autoid.Epc;
import org.autoid.pose.core.autoid.EpcBitLayout;
import org.autoid.pose.core.autoid.NaptrSelection;
import org.autoid.pose.core.autoid.ObjectInfo;
import org.autoid.pose.core.geometry.BoxDimensions;

import java.net.URI;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Optional;
import java.util.function.Function;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

/**
 * The paper's §5.2 chain for one tag, step by step, each with its time and outcome — what the
 * window's Auto-ID tab shows: the reader's reply, the 96 bits by their TDS fields, the
 * pure-identity URI, the ONS query name, the NAPTR records and which one was taken, the PML URL,
 * the PML document and the dimensions and module read from it. It repeats the station's lookup
 * for people to see; it does not feed the station (whose lookups are cached, ObjectLookup).
 * A step that fails stops the chain: the steps after it are {@link Outcome#SKIPPED}.
 */
public final class AutoIdChain {
    public enum StepName {
        READER_REPLY("reader reply"), BITS("96 bits (Tag Data Standard)"), PURE_URI("pure-identity URI"),
        ONS_NAME("ONS query name"), NAPTR("NAPTR records"), PML_URL("PML URL"), PML_DOCUMENT("PML document"),
        DIMENSIONS("dimensions and module");

        public final String title;

        StepName(String title) { this.title = title; }
    }

    public enum Outcome { OK, FAILED, SKIPPED }

    /** One step: its outcome, how long it took, and a one-line result or failure reason. */
    public record Step(StepName name, Outcome outcome, double millis, String text) {}

    /**
     * The whole chain for one tag.
     *
     * @param bits        the TDS fields (empty when the EPC did not decode)
     * @param ons         the ONS answer with its records (null when the chain stopped before it)
     * @param pmlText     the PML document pretty-printed, or as served when it is not XML (null before it)
     * @param pmlRead     the PML elements the dimensions were read from ({@code MSR LABEL="Length"}, ...)
     * @param info        the object found (null unless the chain completed)
     */
    public record Trace(String epcHex, List<Step> steps, List<EpcBitLayout.Field> bits, OnsAnswer ons, String pmlText,
                        List<String> pmlRead, ObjectInfo info) {
        public Trace {
            steps = List.copyOf(steps);
            bits = List.copyOf(bits);
            pmlRead = List.copyOf(pmlRead);
        }

        public Step step(StepName n) {
            return steps.stream().filter(s -> s.name() == n).findFirst().orElseThrow();
        }

        /** The first step that failed, if any. */
        public Optional<Step> failure() {
            return steps.stream().filter(s -> s.outcome() == Outcome.FAILED).findFirst();
        }
    }

    private static final Pattern MSR = Pattern.compile("<(?:\\w+:)?MSR\\b[^>]*LABEL\\s*=\\s*\"(Length|Width|Height|Module)\"",
            Pattern.CASE_INSENSITIVE);

    private final OnsResolver ons;
    private final Function<URI, byte[]> pml;

    /** @param pml fetches a PML document's bytes (the station's PmlClient::fetch, or a classroom fault) */
    public AutoIdChain(OnsResolver ons, Function<URI, byte[]> pml) {
        this.ons = ons;
        this.pml = pml;
    }

    /** Runs the chain for the tag {@code epcHex}, whose read the reader answered with {@code readerReply}. */
    public Trace run(String epcHex, Optional<String> readerReply) {
        Run r = new Run(epcHex);
        r.ok(StepName.READER_REPLY, 0, readerReply.orElse("H" + epcHex + "  (the EPC as the reader printed it)"));
        long t = System.nanoTime();
        Epc epc;
        try {
            epc = Epc.fromHex(epcHex);
            r.bits = EpcBitLayout.of(epc);
            r.ok(StepName.BITS, ms(t), epc.scheme().name().replace('_', '-') + ", " + r.bits.size() + " fields");
        } catch (RuntimeException e) {
            r.fail(StepName.BITS, ms(t), "unknown scheme: " + e.getMessage());
            return r.trace();
        }
        r.ok(StepName.PURE_URI, 0, epc.toPureUri() + "   (tag URI " + epc.toTagUri() + ")");
        t = System.nanoTime();
        OnsAnswer a = ons.explain(epc, NaptrSelection.PML_SERVICE);
        double onsMs = ms(t);
        r.ons = a;
        r.ok(StepName.ONS_NAME, 0, a.domain() + "   (serial dropped, fields reversed, scheme and root appended)");
        if (!a.ok()) {
            r.fail(StepName.NAPTR, onsMs, a.failure().get().getMessage());
            return r.trace();
        }
        long taken = a.records().stream().filter(NaptrSelection.Verdict::selected).count();
        r.ok(StepName.NAPTR, onsMs, a.records().size() + " record(s) from " + a.source() + ", " + taken + " selected");
        URI url = a.urls().get(0);
        r.ok(StepName.PML_URL, 0, url + (a.urls().size() > 1 ? "   (+" + (a.urls().size() - 1) + " fallback)" : ""));
        t = System.nanoTime();
        byte[] doc;
        try {
            doc = pml.apply(url);
        } catch (RuntimeException e) {
            r.fail(StepName.PML_DOCUMENT, ms(t), e.getMessage());
            return r.trace();
        }
        try {
            r.pmlText = PmlText.pretty(doc, url.toString());
        } catch (RuntimeException e) {
            r.pmlText = new String(doc, java.nio.charset.StandardCharsets.UTF_8);
            r.fail(StepName.PML_DOCUMENT, ms(t), e.getMessage());
            return r.trace();
        }
        Matcher m = MSR.matcher(r.pmlText);
        while (m.find()) r.pmlRead.add(m.group(1));
        ObjectInfo info;
        try {
            // Reading the measurements is part of the PML step: a PML without Height fails here.
            info = PmlParser.parse(doc, url.toString()).withEpc(epc);
        } catch (RuntimeException e) {
            r.fail(StepName.PML_DOCUMENT, ms(t), e.getMessage());
            return r.trace();
        }
        r.ok(StepName.PML_DOCUMENT, ms(t), doc.length + " bytes, read: " + String.join(", ", r.pmlRead));
        BoxDimensions d = info.dimensions();
        r.info = info;
        r.ok(StepName.DIMENSIONS, 0, String.format(Locale.ROOT, "L %.3f × W %.3f × H %.3f m, module %.2f mm (%s)",
                d.length(), d.width(), d.height(), d.module() * 1000,
                info.explicitModule().isPresent() ? "stated in the PML" : "default rule min(L/9, W/9, H/5)"));
        return r.trace();
    }

    private static double ms(long t0) {
        return (System.nanoTime() - t0) / 1e6;
    }

    /** The steps so far; a failure skips the rest. */
    private static final class Run {
        final String epcHex;
        final List<Step> steps = new ArrayList<>();
        List<EpcBitLayout.Field> bits = List.of();
        OnsAnswer ons;
        String pmlText;
        final List<String> pmlRead = new ArrayList<>();
        ObjectInfo info;

        Run(String epcHex) { this.epcHex = epcHex; }

        void ok(StepName n, double ms, String text) { steps.add(new Step(n, Outcome.OK, ms, text)); }

        void fail(StepName n, double ms, String reason) { steps.add(new Step(n, Outcome.FAILED, ms, reason)); }

        Trace trace() {
            for (StepName n : StepName.values()) {
                if (steps.stream().noneMatch(s -> s.name() == n)) steps.add(new Step(n, Outcome.SKIPPED, 0, ""));
            }
            return new Trace(epcHex, steps, bits, ons, pmlText, pmlRead, info);
        }
    }
}

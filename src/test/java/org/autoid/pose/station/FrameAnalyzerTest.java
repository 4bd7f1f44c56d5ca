package org.autoid.pose.station;

import org.autoid.pose.adapter.camera.Frame;
import org.autoid.pose.adapter.reader.TagRead;
import org.autoid.pose.core.autoid.Epc;
import org.autoid.pose.core.autoid.ObjectInfo;
import org.autoid.pose.core.geometry.PoseSolver;
import org.autoid.pose.core.geometry.Side;
import org.autoid.pose.core.sim.RenderedScene;
import org.autoid.pose.core.sim.SceneRenderer;
import org.autoid.pose.core.sim.SceneSpec;
import org.autoid.pose.core.vision.DetectorConfig;
import org.autoid.pose.core.vision.image.RgbU8;
import org.junit.jupiter.api.Test;

import java.time.Instant;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Optional;

import static org.assertj.core.api.Assertions.assertThat;

/** The per-frame analysis on its own: one rendered frame, a field of tags, a table of lookup states. */
class FrameAnalyzerTest {
    static final SceneSpec SCENE = SimulatedStation.scene(320, 240, 0).toBuilder().resting(Side.TOP, 0.06, 0.02, 33).build();
    static final String SAMPLE = SimulatedStation.SAMPLE_EPC_HEX;
    /** Another GID-96 of another class (object class 12346): its lookup is a separate entry. */
    static final String OTHER = Epc.parse("urn:epc:id:gid:95100000.12346.1").toHex();

    static Frame frame(RgbU8 image) {
        return new Frame(image, 1, Instant.EPOCH, System.nanoTime(), 0);
    }

    static TagRead tag(String hex) {
        return new TagRead(hex, 1, Instant.EPOCH);
    }

    /** Decodes like the station; answers lookups from {@code states} by hex and records what was asked. */
    static final class Table implements FrameAnalyzer.Lookups {
        final Map<String, LookupState> states;
        final List<String> asked = new ArrayList<>();

        Table(Map<String, LookupState> states) { this.states = states; }

        @Override
        public Optional<Epc> decode(String epcHex) {
            try {
                return Optional.of(Epc.fromHex(epcHex));
            } catch (RuntimeException e) {
                return Optional.empty();
            }
        }

        @Override
        public LookupState state(Epc epc, String epcHex) {
            asked.add(epcHex);
            return states.get(epcHex);
        }
    }

    private static FrameAnalyzer analyzer() {
        return new FrameAnalyzer(SCENE.camera(), false, PoseSolver.DEFAULT_MODULE_TOLERANCE, DetectorConfig.defaults());
    }

    private static ObjectInfo sampleBox() {
        return ObjectInfo.of(null, SCENE.box().length(), SCENE.box().width(), SCENE.box().height(), SCENE.box().module(), "box");
    }

    /** Issue 13: a tag that arrived and no track holds yet makes the frame whole; once bound, regions again. */
    @Test
    void anArrivedUnboundTagMakesTheFrameWhole() {
        RenderedScene scene = SceneRenderer.render(SCENE);
        FrameAnalyzer fa = new FrameAnalyzer(SCENE.camera(), false, PoseSolver.DEFAULT_MODULE_TOLERANCE, DetectorConfig.defaults(), 15,
                org.autoid.pose.core.track.AntennaZones.NONE);
        Table table = new Table(Map.of(SAMPLE, new LookupState.Found(sampleBox())));
        List<Boolean> regions = new ArrayList<>();
        List<String> boundBy = new ArrayList<>();
        for (int i = 0; i < 8; i++) {
            Instant t = Instant.EPOCH.plusMillis(100L * i);
            // the tag arrives with frame 4
            List<TagRead> field = i < 4 ? List.of() : List.of(new TagRead(SAMPLE, 1, Instant.EPOCH.plusMillis(400)));
            FrameAnalyzer.Analysis a = fa.analyze(new Frame(scene.image(), i, t, System.nanoTime(), 0), field, table);
            regions.add(a.regionsOnly());
            if (!a.results().isEmpty()) {
                assertThat(a.results().get(0).status()).isEqualTo(TagResult.Status.OK);
                boundBy.add(a.results().get(0).boundBy());
            }
        }
        assertThat(regions.subList(0, 5)).containsExactly(false, true, true, true, false);
        // whole frames while the tag waits for its binding, regions from the frame after it is bound
        int bound = 0;
        while (bound < boundBy.size() && boundBy.get(bound) == null) bound++;
        assertThat(bound).as("bound within the run: %s", boundBy).isLessThan(3);
        for (int i = 5; i < 8; i++) assertThat(regions.get(i)).as("frame %d (bound by %s)", i, boundBy).isEqualTo(i - 4 > bound);
    }

    @Test
    void everyTagInTheFieldGetsItsOutcomeInFieldOrder() {
        RenderedScene scene = SceneRenderer.render(SCENE);
        Table table = new Table(Map.of(SAMPLE, new LookupState.Found(sampleBox()), OTHER, new LookupState.Pending()));
        FrameAnalyzer.Analysis a = analyzer().analyze(frame(scene.image()), List.of(tag(OTHER), tag("ABCD"), tag(SAMPLE)), table);

        assertThat(a.detection()).isNotNull();
        assertThat(a.detection().markers()).isNotEmpty();
        assertThat(a.results()).extracting(TagResult::epcHex).containsExactly(OTHER, "ABCD", SAMPLE);
        assertThat(a.results()).extracting(TagResult::status)
                .containsExactly(TagResult.Status.LOOKUP_PENDING, TagResult.Status.LOOKUP_FAILED, TagResult.Status.OK);
        assertThat(a.results().get(1).message()).contains("not an EPC this station decodes");
        TagResult ok = a.results().get(2);
        // the box found by the lookup carries the tag's EPC
        assertThat(ok.info()).isPresent();
        assertThat(ok.info().get().epc().map(Epc::toHex)).contains(SAMPLE);
        assertThat(ok.pose().estimate().pose().centre().minus(scene.truth().pose().centre()).norm()).isLessThan(0.001);
        assertThat(table.asked).containsExactly(OTHER, SAMPLE); // the undecodable tag is never looked up
        assertThat(a.detectNanos()).isPositive();
    }

    @Test
    void aFailedLookupKeepsItsReasonAndAnEmptyFieldHasNoResults() {
        RenderedScene scene = SceneRenderer.render(SCENE);
        FrameAnalyzer fa = analyzer();
        Table failed = new Table(Map.of(SAMPLE, new LookupState.Failed("ONS: no NAPTR for the class", 0)));
        FrameAnalyzer.Analysis a = fa.analyze(frame(scene.image()), List.of(tag(SAMPLE)), failed);
        assertThat(a.results()).singleElement().satisfies(r -> {
            assertThat(r.status()).isEqualTo(TagResult.Status.LOOKUP_FAILED);
            assertThat(r.message()).isEqualTo("ONS: no NAPTR for the class");
            assertThat(r.pose()).isNull();
        });

        FrameAnalyzer.Analysis none = fa.analyze(frame(scene.image()), List.of(), failed);
        assertThat(none.results()).isEmpty();
        assertThat(none.detection().markers()).isNotEmpty(); // detection runs without tags too
    }

    @Test
    void aFrameOfAnotherSizeIsAnErrorPerTagWithoutDetection() {
        FrameAnalyzer.Analysis a = analyzer().analyze(frame(new RgbU8(160, 120)), List.of(tag(SAMPLE)),
                new Table(Map.of(SAMPLE, new LookupState.Found(sampleBox()))));
        assertThat(a.detection()).isNull();
        assertThat(a.results()).singleElement().satisfies(r -> {
            assertThat(r.status()).isEqualTo(TagResult.Status.ERROR);
            assertThat(r.message()).isEqualTo("frame is 160x120 but the camera file says 320x240");
        });
    }

    /**
     * Issue 13, "bound within 3 frames of the arrival's read": a second identical box put down while the first is
     * tracked. The region search looks only around the first box's marker, so before the change detector the second
     * marker was found only when its tag arrived (a whole frame then): first seen after the read that brought the
     * tag, so not covered by it, and bound one poll later (8 frames here). Seen as it comes into view, before that
     * read, it is bound as soon as its track is born. The reader's reads are scripted: asked for every 250 ms,
     * answered 10 ms later, each holding the boxes on the table when it was asked for; the periodic whole-frame
     * search is out of the way (every 1000 frames), so only the change detector can find the box early. Played with and
     * without the station's read on sight (an extra read when the binder awaits one): within 3 frames both ways.
     */
    @Test
    void aBoxPutDownBesideATrackedOneIsSeenBeforeItsReadAndBoundWithinThreeFrames() {
        Map<String, Integer> onSight = framesToPose(true), polled = framesToPose(false);
        List<org.autoid.pose.core.sim.TableScript.Actor> actors = demoScript().actors();
        // frames in the field until the first pose, the frame that brought the tag being frame 1
        assertThat(onSight.get(actors.get(0).epcHex())).as("the first box, alone: %s", onSight).isLessThanOrEqualTo(3);
        assertThat(onSight.get(actors.get(1).epcHex())).as("the second box, beside the tracked first: %s", onSight).isLessThanOrEqualTo(3);
        assertThat(polled.get(actors.get(1).epcHex())).as("the second box without a read on sight: %s", polled).isLessThanOrEqualTo(3);
    }

    /**
     * The per-frame matcher's pose for a track being born (docs/station.md "Stills and live feeds"): box A's tag is
     * read while A is out of view; box C of the same class is put down just after that read, its tag read by the
     * next poll. In a live feed C's marker is the one marker fitting A's box, and the young track is not covered by
     * any read yet: no frame may give A the pose of C (before this rule, the first three did). The same frames as stills (a folder of pictures) keep
     * today's behaviour, the pose from the frame alone — which is what shows that the live rule is what holds.
     */
    @Test
    void aBoxPutDownUnreadNeverCarriesTheReadBoxsPoseInALiveFeed() {
        String a = Epc.parse("urn:epc:id:gid:95100000.12345.7").toHex();
        String c = Epc.parse("urn:epc:id:gid:95100000.12345.8").toHex();
        RenderedScene scene = SceneRenderer.render(SCENE); // box C, in view from the first frame (0.17 s)
        List<String> live = outcomesOfA(scene, a, c, false), stills = outcomesOfA(scene, a, c, true);
        assertThat(live).as("box A's results in the live feed").hasSize(30).containsOnly("AMBIGUOUS");
        assertThat(stills.get(0)).as("box A's first result as a still: %s", stills).isEqualTo("OK");
    }

    /** A's status per frame. In a live feed C's too must never be ok: once its tag is read (0.41 s) nothing tells whether A or C was put down. */
    private static List<String> outcomesOfA(RenderedScene scene, String a, String c, boolean still) {
        FrameAnalyzer fa = new FrameAnalyzer(SCENE.camera(), false, PoseSolver.DEFAULT_MODULE_TOLERANCE, DetectorConfig.defaults(), 15,
                org.autoid.pose.core.track.AntennaZones.NONE);
        Table table = new Table(Map.of(a, new LookupState.Found(sampleBox()), c, new LookupState.Found(sampleBox())));
        List<String> ofA = new ArrayList<>();
        for (int i = 0; i < 30; i++) {
            double t = 0.17 + i / 30.0;
            double request = 0.15 + Math.floor((t - 0.16) / 0.25) * 0.25; // polled every 250 ms, answered 10 ms later
            List<TagRead> field = new ArrayList<>(List.of(new TagRead(a, 1, at(0.16))));
            if (t >= 0.41) field.add(new TagRead(c, 1, at(0.41)));
            FrameAnalyzer.ReadState reads = new FrameAnalyzer.ReadState() {
                @Override public Instant arrivedAt(TagRead tag) { return tag.time(); }
                @Override public java.util.Set<Integer> antennas(TagRead tag) { return java.util.Set.of(1); }
                @Override public Instant readAt(TagRead tag) { return at(request); }
                @Override public Instant lastReadAt() { return at(request); }
            };
            FrameAnalyzer.Analysis an = fa.analyze(new Frame(scene.image(), i, at(t), System.nanoTime(), 0, null, still), field, table, reads);
            ofA.add(an.results().get(0).status().name());
            if (!still && field.size() > 1) assertThat(an.results().get(1).status()).as("C at frame %d", i).isEqualTo(TagResult.Status.AMBIGUOUS);
        }
        return ofA;
    }

    private static org.autoid.pose.core.sim.TableScript demoScript() {
        return org.autoid.pose.core.sim.TableScript.demo(org.autoid.pose.core.sim.TableScript.Options.of(2, true),
                SimulatedStation.scene(320, 240, 2).camera().heightM());
    }

    /** Frames each tag is in the field until its first pose; {@code onSight}: reads asked for as the station does when the binder awaits one. */
    private static Map<String, Integer> framesToPose(boolean onSight) {
        SceneSpec scene = SimulatedStation.scene(320, 240, 2);
        org.autoid.pose.core.sim.TableScript script = demoScript();
        List<org.autoid.pose.core.sim.TableScript.Actor> actors = script.actors();
        assertThat(actors.get(1).arriveS()).isEqualTo(2.1, org.assertj.core.data.Offset.offset(1e-9));
        FrameAnalyzer fa = new FrameAnalyzer(scene.camera(), false, PoseSolver.DEFAULT_MODULE_TOLERANCE, DetectorConfig.defaults(), 1000,
                org.autoid.pose.core.track.AntennaZones.NONE);
        Map<String, LookupState> found = new java.util.HashMap<>();
        for (var a : actors) found.put(a.epcHex(), new LookupState.Found(sampleBox()));
        Table table = new Table(found);
        ScriptedReads reads = new ScriptedReads(script, 0.15, 0.25, 0.01); // box 1 appears at 2.10 s, the read that sees it is asked for at 2.15 s
        Map<String, Integer> framesInField = new java.util.HashMap<>(), framesToPose = new java.util.HashMap<>();
        for (int i = 0; i <= 95; i++) {
            double t = i / 30.0;
            var r = org.autoid.pose.adapter.camera.SimulatedTableCamera.render(scene.toBuilder().seed(i + 1).build(), script, t);
            List<TagRead> field = reads.fieldAt(t);
            FrameAnalyzer.Analysis a = fa.analyze(new Frame(r.image(), i, at(t), System.nanoTime(), 0), field, table, reads);
            // Station + TagPoller.readSoon: 5 ms after the frame, at most one pending, none within 50 ms of the last request
            if (onSight && a.identity().bindings().awaitsRead()) reads.askSoon(t + 0.005);
            for (TagResult res : a.results()) {
                int n = framesInField.merge(res.epcHex(), 1, Integer::sum);
                if (res.status() == TagResult.Status.OK) {
                    framesToPose.putIfAbsent(res.epcHex(), n);
                    // never under the other box's EPC: the pose is this box's own
                    var truth = r.boxes().stream().filter(b -> b.epcHex().equals(res.epcHex())).findFirst().orElseThrow();
                    assertThat(res.pose().estimate().pose().centre().minus(truth.truth().pose().centre()).norm()).as("frame %d, %s", i, res.epcHex())
                            .isLessThan(0.002);
                }
            }
        }
        return framesToPose;
    }

    private static Instant at(double s) {
        return Instant.EPOCH.plusNanos(Math.round(s * 1e9));
    }

    /**
     * A reader asked for a read every {@code period} s from {@code first} s, each answered {@code replyS} later and
     * holding the boxes present when it was asked for; a tag arrives with the reply of the first read that holds it.
     * {@link #fieldAt} sets the time the other answers are for (the frame's).
     */
    private static final class ScriptedReads implements FrameAnalyzer.ReadState {
        private final org.autoid.pose.core.sim.TableScript script;
        private final double first, period, replyS;
        private final java.util.TreeSet<Double> extra = new java.util.TreeSet<>();
        private double lastRequest = Double.NaN;

        ScriptedReads(org.autoid.pose.core.sim.TableScript script, double first, double period, double replyS) {
            this.script = script;
            this.first = first;
            this.period = period;
            this.replyS = replyS;
        }

        /** The station's read on sight ({@code TagPoller.readSoon}): an extra read asked for at {@code s} s, unless one is pending or one was asked for within 50 ms. */
        void askSoon(double s) {
            if (!extra.isEmpty() && extra.last() > s - 0.005 - replyS) return; // pending: asked for and not answered by the frame that asks
            double last = Math.max(extra.isEmpty() ? Double.NEGATIVE_INFINITY : extra.last(),
                    s < first ? Double.NEGATIVE_INFINITY : first + Math.floor((s - first) / period) * period);
            extra.add(Math.max(s, last + 0.05));
        }

        /** The field at {@code t}: every tag some read answered by then held (no box leaves in this script's first 4 s). */
        List<TagRead> fieldAt(double t) {
            java.util.TreeSet<Double> asked = new java.util.TreeSet<>(extra.headSet(t - replyS + 1e-9, true));
            for (double q = first; q <= t - replyS + 1e-9; q += period) asked.add(q);
            lastRequest = asked.isEmpty() ? Double.NaN : asked.last();
            List<TagRead> out = new ArrayList<>();
            for (int b = 0; b < script.actors().size(); b++)
                for (double q : asked)
                    if (script.at(q).get(b).present()) {
                        out.add(new TagRead(script.actors().get(b).epcHex(), 1, at(q + replyS)));
                        break;
                    }
            return out;
        }

        @Override public Instant arrivedAt(TagRead tag) { return tag.time(); }
        @Override public java.util.Set<Integer> antennas(TagRead tag) { return java.util.Set.of(1); }
        @Override public Instant readAt(TagRead tag) { return at(lastRequest); }
        @Override public Instant lastReadAt() { return Double.isNaN(lastRequest) ? null : at(lastRequest); }
    }
}

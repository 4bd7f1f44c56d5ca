package org.autoid.pose.app.cli;

import org.autoid.pose.adapter.image.RenderedScenes;
import org.autoid.pose.app.cli.options.ExitCodes;
import org.autoid.pose.app.cli.options.UsageErrors;
import org.autoid.pose.core.geometry.ExactCamera;
import org.autoid.pose.core.geometry.PaperCamera;
import org.autoid.pose.core.geometry.PoseSolver;
import org.autoid.pose.core.pose.ErrorTable;
import org.autoid.pose.core.pose.FramePose;
import org.autoid.pose.core.pose.FrameStatus;
import org.autoid.pose.core.pose.PoseFinder;
import org.autoid.pose.core.sim.GroundTruth;
import org.autoid.pose.core.sim.RenderedScene;
import org.autoid.pose.core.sim.SceneSpec;
import org.autoid.pose.core.sim.SceneSuites;
import org.autoid.pose.core.vision.DetectionResult;
import org.autoid.pose.core.vision.MarkerDetector;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;

import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;

/**
 * {@code pose accuracy}: renders the named suites, finds the pose in every frame with the exact
 * and the paper's model, and prints the error table against the renderer's ground truth.
 */
@Command(name = "accuracy", mixinStandardHelpOptions = true,
        description = "Accuracy over rendered suites (detection rate, wrong sides, position and yaw errors), exact and paper model.")
public final class AccuracyCommand implements Callable<Integer> {
    @Option(names = "--suite", split = ",", description = "Suites (default: all but the empty tables). Known: ${COMPLETION-CANDIDATES}",
            completionCandidates = Suites.class) List<String> suites;
    @Option(names = "--count", defaultValue = "500", description = "Scenes per suite (default ${DEFAULT-VALUE}).") int count;
    @Option(names = "--seed", defaultValue = "2002") long seed;
    @Option(names = "--motion-px", description = "Override the motion blur length (px) of every scene.") Double motionPx;
    @Option(names = "--verbose", description = "Print every miss and wrong side.") boolean verbose;
    @Option(names = "--size", description = "Render every suite with the paper rig at WxH (e.g. 640x480) instead of its own size.") String size;
    @Spec CommandSpec spec;

    static final class Suites extends java.util.ArrayList<String> {
        Suites() { super(SceneSuites.names()); }
    }

    @Override
    public Integer call() {
        List<String> names = suites != null ? suites : SceneSuites.names().stream().filter(s -> !SceneSuites.isEmpty(s)).toList();
        for (String n : names) if (!SceneSuites.names().contains(n)) throw UsageErrors.of(spec, "--suite: no suite '" + n + "' (known: " + String.join(", ", SceneSuites.names()) + ")");
        if (count < 1) throw UsageErrors.of(spec, "--count must be >= 1, was " + count);
        int w = 0, h = 0;
        if (size != null) {
            String[] wh = size.toLowerCase(Locale.ROOT).split("x");
            try {
                if (wh.length != 2) throw new NumberFormatException();
                w = Integer.parseInt(wh[0].trim()); h = Integer.parseInt(wh[1].trim());
            } catch (NumberFormatException e) { throw UsageErrors.of(spec, "--size must be WxH, e.g. 640x480 (was " + size + ")"); }
            if (w < 16 || h < 8) throw UsageErrors.of(spec, "--size " + size + " is too small");
        }
        String at = size == null ? "" : " @" + w + "x" + h;
        System.out.println(ErrorTable.header());
        for (String name : names) {
            ErrorTable exact = new ErrorTable(), paper = new ErrorTable();
            int falsePositives = 0, cellsUnreadable = 0;
            MarkerDetector det = new MarkerDetector();
            scene = -1;
            for (SceneSpec spec0 : SceneSuites.suite(name, count, seed, w, h)) {
                scene++;
                SceneSpec spec = motionPx == null ? spec0 : spec0.toBuilder().motion(motionPx, spec0.motion().angleDeg()).build();
                RenderedScene rendered = RenderedScenes.renderWithJpeg(spec);
                // As the batch path finds it: the detector's first search, its thorough one where that saw no marker of this box.
                PoseFinder.Search search = new PoseFinder(new PoseSolver(new ExactCamera(spec.camera()), PoseSolver.DEFAULT_MODULE_TOLERANCE))
                        .find(det, rendered.image(), spec.box());
                DetectionResult d = search.detection();
                GroundTruth gt = rendered.truth();
                if (gt == null) { if (d.found()) falsePositives++; continue; }
                FramePose fp = search.pose();
                if (fp.status() == FrameStatus.NO_MARKER && fp.message().contains(CELLS_UNREADABLE)) cellsUnreadable++;
                score(exact, fp, gt, d, "exact");
                score(paper, new PoseFinder(new PoseSolver(new PaperCamera(spec.camera()), PoseSolver.PAPER_MODULE_TOLERANCE)).find(d, spec.box()), gt, d, null);
            }
            if (SceneSuites.isEmpty(name)) System.out.printf(Locale.ROOT, "| %s%s | %d | false positives: %d | | | | | | | |%n", name, at, count, falsePositives);
            else {
                System.out.println(exact.row(name + at + " (exact)"));
                System.out.println(paper.row(name + at + " (paper)"));
                int missed = exact.frames() - exact.detected();
                if (missed > 0) System.out.printf(Locale.ROOT, "  %s%s: %d of %d misses are no-marker saying the marker was seen but its cells unreadable%n",
                        name, at, cellsUnreadable, missed);
            }
        }
        return ExitCodes.OK;
    }

    /** What a no-marker message says when the detector saw the marker's outline but could not read its cells. */
    static final String CELLS_UNREADABLE = "cells unreadable";

    /** Index of the scene being scored in its suite, for --verbose. */
    private int scene;

    private void score(ErrorTable t, FramePose fp, GroundTruth gt, DetectionResult d, String label) {
        if (fp.status() != FrameStatus.OK) {
            t.missed();
            if (verbose && label != null) System.err.println("miss #" + scene + ": side " + gt.sideUp() + " at " + gt.centre() + ": " + fp.message() + " " + d.rejections());
            return;
        }
        var p = fp.estimate().pose();
        if (verbose && label != null && p.sideUp().number != gt.sideUp()) System.err.println("WRONG #" + scene + ": side " + p.sideUp().number + " truth " + gt.sideUp());
        t.add(gt.sideUp(), gt.pose().centre().x(), gt.pose().centre().y(), gt.pose().yawDeg(), p.sideUp().number, p.centre().x(), p.centre().y(), p.yawDeg());
    }
}

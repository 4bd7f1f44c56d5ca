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
import java.util.concurrent.Callable;

/**
 * {@code pose accuracy}: renders the named suites, finds the pose in every frame with the exact
 * and the paper's model, and prints the error table against the renderer's ground truth.
 */
@Command(name = "accuracy", mixinStandardHelpOptions = true,
        description = "Accuracy over rendered suites (detection rate, wrong sides, position and yaw errors), exact and paper model.")
public final class AccuracyCommand implements Callable<Integer> {
    @Option(names = "--suite", split = ",", description = "Suites (default: all but empty-table). Known: ${COMPLETION-CANDIDATES}",
            completionCandidates = Suites.class) List<String> suites;
    @Option(names = "--count", defaultValue = "500", description = "Scenes per suite (default ${DEFAULT-VALUE}).") int count;
    @Option(names = "--seed", defaultValue = "2002") long seed;
    @Option(names = "--motion-px", description = "Override the motion blur length (px) of every scene.") Double motionPx;
    @Option(names = "--verbose", description = "Print every miss and wrong side.") boolean verbose;
    @Spec CommandSpec spec;

    static final class Suites extends java.util.ArrayList<String> {
        Suites() { super(SceneSuites.names()); }
    }

    @Override
    public Integer call() {
        List<String> names = suites != null ? suites : SceneSuites.names().stream().filter(s -> !s.equals(SceneSuites.EMPTY_TABLE)).toList();
        for (String n : names) if (!SceneSuites.names().contains(n)) throw UsageErrors.of(spec, "--suite: no suite '" + n + "' (known: " + String.join(", ", SceneSuites.names()) + ")");
        if (count < 1) throw UsageErrors.of(spec, "--count must be >= 1, was " + count);
        System.out.println(ErrorTable.header());
        for (String name : names) {
            ErrorTable exact = new ErrorTable(), paper = new ErrorTable();
            int falsePositives = 0;
            MarkerDetector det = new MarkerDetector();
            for (SceneSpec spec0 : SceneSuites.suite(name, count, seed)) {
                SceneSpec spec = motionPx == null ? spec0 : spec0.toBuilder().motion(motionPx, spec0.motion().angleDeg()).build();
                RenderedScene scene = RenderedScenes.renderWithJpeg(spec);
                DetectionResult d = det.detect(scene.image());
                GroundTruth gt = scene.truth();
                if (gt == null) { if (d.found()) falsePositives++; continue; }
                score(exact, new PoseFinder(new PoseSolver(new ExactCamera(spec.camera()), 0.12)).find(d, spec.box()), gt, d, "exact");
                score(paper, new PoseFinder(new PoseSolver(new PaperCamera(spec.camera()), 0.12)).find(d, spec.box()), gt, d, null);
            }
            if (name.equals(SceneSuites.EMPTY_TABLE)) System.out.printf("| %s | %d | false positives: %d | | | | | | | |%n", name, count, falsePositives);
            else {
                System.out.println(exact.row(name + " (exact)"));
                System.out.println(paper.row(name + " (paper)"));
            }
        }
        return ExitCodes.OK;
    }

    private void score(ErrorTable t, FramePose fp, GroundTruth gt, DetectionResult d, String label) {
        if (fp.status() != FrameStatus.OK) {
            t.missed();
            if (verbose && label != null) System.err.println("miss: side " + gt.sideUp() + " at " + gt.centre() + ": " + fp.message() + " " + d.rejections());
            return;
        }
        var p = fp.estimate().pose();
        if (verbose && label != null && p.sideUp().number != gt.sideUp()) System.err.println("WRONG side " + p.sideUp().number + " truth " + gt.sideUp());
        t.add(gt.sideUp(), gt.pose().centre().x(), gt.pose().centre().y(), gt.pose().yawDeg(), p.sideUp().number, p.centre().x(), p.centre().y(), p.yawDeg());
    }
}

package org.autoid.pose.app.cli.batch;

import me.tongfei.progressbar.ProgressBar;
import me.tongfei.progressbar.ProgressBarBuilder;
import me.tongfei.progressbar.ProgressBarStyle;
import org.autoid.pose.adapter.files.AtomicFiles;
import org.autoid.pose.adapter.files.CameraFile;
import org.autoid.pose.adapter.files.PoseRecord;
import org.autoid.pose.adapter.files.PoseRecordWriter;
import org.autoid.pose.adapter.image.ImageFiles;
import org.autoid.pose.adapter.pml.PmlFiles;
import org.autoid.pose.app.cli.options.CameraModelKind;
import org.autoid.pose.app.cli.options.ExitCodes;
import org.autoid.pose.app.cli.options.PolarityConverter;
import org.autoid.pose.app.cli.options.UsageErrors;
import org.autoid.pose.core.autoid.Epc;
import org.autoid.pose.core.autoid.ObjectInfo;
import org.autoid.pose.core.geometry.CameraModel;
import org.autoid.pose.core.geometry.CameraParams;
import org.autoid.pose.core.geometry.ExactCamera;
import org.autoid.pose.core.geometry.PaperCamera;
import org.autoid.pose.core.geometry.PoseSolver;
import org.autoid.pose.core.pose.ErrorTable;
import org.autoid.pose.core.pose.FramePose;
import org.autoid.pose.core.pose.PoseFinder;
import org.autoid.pose.core.vision.DetectorConfig;
import org.autoid.pose.core.vision.MarkerDetector;
import org.autoid.pose.core.vision.Polarity;
import org.autoid.pose.core.vision.image.RgbU8;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;

import java.io.BufferedWriter;
import java.io.IOException;
import java.io.OutputStreamWriter;
import java.io.PrintWriter;
import java.io.Writer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.concurrent.Callable;

/**
 * {@code pose --batch PATH... --camera camera.json --pml box.pml}: one pose line per image, in
 * input order, images processed in parallel on all cores.
 */
@Command(name = "batch", mixinStandardHelpOptions = true, sortOptions = false,
        description = {"Pose of the box in each image (PNG, JPEG, BMP files or folders of them), one line per image.",
                "Exit 0 when every image was read, 1 when some failed, 2 for bad arguments."})
public final class BatchCommand implements Callable<Integer> {
    public enum Format { jsonl, csv }

    @Spec CommandSpec spec;
    @Parameters(arity = "1..*", paramLabel = "PATH", description = "Image files or folders.") List<Path> paths;
    @Option(names = "--camera", required = true, paramLabel = "FILE", description = "Camera JSON (geometry.md).") Path camera;
    @Option(names = "--pml", required = true, paramLabel = "FILE", description = "PML file of the box.") Path pml;
    @Option(names = "--model", defaultValue = "exact", converter = CameraModelKind.Converter.class, description = "exact (default) or paper.") CameraModelKind model;
    @Option(names = "--polarity", defaultValue = "auto", converter = PolarityConverter.class, description = "auto (default), light or dark.") Polarity polarity;
    @Option(names = "--format", defaultValue = "jsonl", description = "jsonl (default) or csv.") Format format;
    @Option(names = "--out", paramLabel = "FILE", description = "Write here instead of stdout (complete or not at all).") Path out;
    @Option(names = "--truth", paramLabel = "FILE", description = "Ground truth JSON lines: print the error table to stderr.") Path truth;
    @Option(names = "--epc", description = "EPC to report (default: the PML's).") String epcText;
    @Option(names = "--threads", description = "Worker threads (default: all cores).") Integer threads;
    @Option(names = "--quiet", description = "No progress bar.") boolean quiet;

    @Override
    public Integer call() throws Exception {
        PrintWriter err = spec.commandLine().getErr();
        CameraParams cam;
        ObjectInfo info;
        Map<String, TruthFile.Truth> truths = null;
        String epc;
        try {
            cam = CameraFile.read(camera);
            info = PmlFiles.load(pml);
            epc = epcText != null ? Epc.parse(epcText).toPureUri() : info.epc().map(Epc::toPureUri).orElse(null);
            if (truth != null) truths = TruthFile.read(truth);
        } catch (Exception e) {
            throw UsageErrors.of(spec, e.getMessage());
        }
        List<Path> images = ImageList.expand(paths);
        CameraModel cm = model.paper() ? new PaperCamera(cam) : new ExactCamera(cam);
        PoseFinder finder = new PoseFinder(new PoseSolver(cm, PoseSolver.defaultModuleTolerance(cm)));
        DetectorConfig dc = DetectorConfig.defaults().withPolarity(polarity);
        ThreadLocal<MarkerDetector> detectors = ThreadLocal.withInitial(() -> new MarkerDetector(dc));

        Path tmp = null;
        Writer w;
        try {
            if (out != null) {
                tmp = AtomicFiles.temporaryFor(out);
                w = Files.newBufferedWriter(tmp, StandardCharsets.UTF_8);
            } else w = new BufferedWriter(new OutputStreamWriter(System.out, StandardCharsets.UTF_8));
        } catch (IOException e) {
            throw UsageErrors.of(spec, "cannot write --out " + out + ": " + e.getMessage());
        }
        Map<String, Integer> counts = new java.util.LinkedHashMap<>();
        for (String s : new String[] {"ok", "no-marker", "ambiguous", "error"}) counts.put(s, 0);
        ErrorTable table = new ErrorTable();
        final Map<String, TruthFile.Truth> truthMap = truths;
        long t0 = System.nanoTime();
        int n = threads != null && threads > 0 ? threads : Runtime.getRuntime().availableProcessors();
        boolean bar = !quiet && Terminal.stderrIsTerminal();
        try (PoseRecordWriter rw = new PoseRecordWriter(w, format == Format.csv ? PoseRecordWriter.Format.CSV : PoseRecordWriter.Format.JSONL);
             ProgressBar pb = bar ? new ProgressBarBuilder().setTaskName("poses").setInitialMax(images.size())
                     .setStyle(ProgressBarStyle.ASCII).setConsumer(new me.tongfei.progressbar.ConsoleProgressBarConsumer(System.err)).build() : null) {
            OrderedParallel.run(images.iterator(), n, 4 * n, img -> process(img, cm, finder, detectors.get(), info, epc), rec -> {
                try {
                    rw.write(rec);
                } catch (IOException e) {
                    throw new java.io.UncheckedIOException(e);
                }
                counts.merge(rec.status(), 1, Integer::sum);
                if (truthMap != null) score(truthMap, rec, table);
                if (pb != null) pb.step();
            });
        } catch (java.io.UncheckedIOException e) {
            if (tmp != null) Files.deleteIfExists(tmp);
            err.println("pose batch: writing " + (out != null ? out : "stdout") + " failed: " + e.getCause().getMessage());
            return ExitCodes.SOME_FAILED;
        }
        if (tmp != null) {
            w.close();
            AtomicFiles.commit(tmp, out);
        }
        double secs = (System.nanoTime() - t0) / 1e9;
        err.println(String.format(Locale.ROOT, "%d images: %d ok, %d no-marker, %d ambiguous, %d error in %.2f s (%s model)",
                images.size(), counts.get("ok"), counts.get("no-marker"), counts.get("ambiguous"), counts.get("error"), secs, model));
        if (truthMap != null) {
            err.println(ErrorTable.header());
            err.println(table.row(model + " model"));
        }
        err.flush();
        return counts.get("error") > 0 ? ExitCodes.SOME_FAILED : ExitCodes.OK;
    }

    private static void score(Map<String, TruthFile.Truth> truths, PoseRecord rec, ErrorTable table) {
        TruthFile.Truth t = truths.get(Path.of(rec.image()).getFileName().toString());
        if (t == null) return;
        if (rec.sideUp() == null) table.missed();
        else table.add(t.sideUp(), t.xM(), t.yM(), t.yawDeg(), rec.sideUp(), rec.xM(), rec.yM(), rec.yawDeg());
    }

    static PoseRecord process(Path img, CameraModel cm, PoseFinder finder, MarkerDetector det, ObjectInfo info, String epc) {
        String name = img.toString();
        try {
            RgbU8 frame = ImageFiles.read(img);
            CameraParams p = cm.params();
            if (frame.width != p.width() || frame.height != p.height())
                return PoseRecord.error(name, epc, "image is " + frame.width + "x" + frame.height + " but the camera file says "
                        + p.width() + "x" + p.height());
            FramePose fp = finder.find(det, frame, info.dimensions()).pose();
            return PoseRecord.of(name, epc, fp, finder.solver().moduleTolerance());
        } catch (Exception | OutOfMemoryError e) {
            return PoseRecord.error(name, epc, e.getMessage() != null ? e.getMessage() : e.toString());
        }
    }
}

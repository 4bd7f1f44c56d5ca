package org.autoid.pose.app.cli;

import org.autoid.pose.adapter.files.CameraFile;
import org.autoid.pose.adapter.image.ImageFiles;
import org.autoid.pose.app.cli.options.ExitCodes;
import org.autoid.pose.app.cli.options.PolarityConverter;
import org.autoid.pose.app.cli.options.UsageErrors;
import org.autoid.pose.core.calib.CalibrationException;
import org.autoid.pose.core.calib.CalibrationReport;
import org.autoid.pose.core.calib.CalibrationSheet;
import org.autoid.pose.core.calib.CameraCalibrator;
import org.autoid.pose.core.calib.SheetView;
import org.autoid.pose.core.print.PageSize;
import org.autoid.pose.core.vision.DetectorConfig;
import org.autoid.pose.core.vision.MarkerDetector;
import org.autoid.pose.core.vision.Polarity;
import org.autoid.pose.core.vision.image.RgbU8;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;
import picocli.CommandLine;

import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.Callable;

/**
 * {@code pose calibrate --images cal1.png cal2.png ... --sheet letter|a4 --out camera.json}: fits the
 * camera model to views of the calibration sheet (docs/calibration.md).
 */
@Command(name = "calibrate", mixinStandardHelpOptions = true,
        description = "Fit the camera (height, tilt, field of view, lens k) to photos of the calibration sheet lying flat on the table; write camera.json.")
public final class CalibrateCommand implements Callable<Integer> {
    @Spec CommandLine.Model.CommandSpec spec;
    @Option(names = "--images", required = true, arity = "1..*", paramLabel = "IMAGE") List<Path> images;
    @Option(names = "--sheet", required = true, paramLabel = "letter|a4", description = "The printed calibration sheet (pose markers --calibration --page PAGE).") String sheet;
    @Option(names = "--sheet-origin", paramLabel = "X,Y,YAWDEG", split = ",",
            description = "The first view's sheet centre (metres, world frame: origin below the camera) and yaw; fixed in the fit.") List<Double> sheetOrigin;
    @Option(names = "--sheet-z", paramLabel = "Z", split = ",", description = "Per image, the height (metres) of the surface the sheet lies on (default 0: the table).") List<Double> sheetZ;
    @Option(names = "--width", paramLabel = "W", description = "Expected image width (pixels); images of another size are refused.") Integer width;
    @Option(names = "--height", paramLabel = "H", description = "Expected image height (pixels).") Integer height;
    @Option(names = "--lens-k", paramLabel = "K", description = "Keep the lens k fixed at K instead of fitting it.") Double lensK;
    @Option(names = "--height-m", paramLabel = "M", description = "Keep the camera height fixed (measured, metres).") Double heightM;
    @Option(names = "--fov", paramLabel = "DEG", description = "Keep the horizontal field of view fixed (degrees).") Double fov;
    @Option(names = "--fit-principal-point", description = "Also fit cx, cy (default: the image centre).") boolean fitPrincipalPoint;
    @Option(names = "--max-rms-px", defaultValue = "0.5", paramLabel = "PX", description = "Refuse a fit whose reprojection RMS exceeds this (default ${DEFAULT-VALUE}).") double maxRms;
    @Option(names = "--polarity", defaultValue = "auto", paramLabel = "auto|light|dark", converter = PolarityConverter.class,
            description = "How the sheet was printed (default ${DEFAULT-VALUE}).") Polarity polarity;
    @Option(names = "--out", required = true, paramLabel = "camera.json") Path out;

    @Override
    public Integer call() throws Exception {
        PrintWriter w = spec.commandLine().getOut();
        CalibrationSheet s;
        try {
            s = CalibrationSheet.of(PageSize.parse(sheet));
        } catch (IllegalArgumentException e) {
            throw UsageErrors.of(spec, "--sheet: " + e.getMessage());
        }
        if (sheetOrigin != null && sheetOrigin.size() != 3) throw UsageErrors.of(spec, "--sheet-origin takes X,Y,YAWDEG");
        if (sheetZ != null && sheetZ.size() != images.size()) throw UsageErrors.of(spec, "--sheet-z needs one value per image (" + images.size() + ")");
        MarkerDetector det = new MarkerDetector(DetectorConfig.defaults().withPolarity(polarity));
        List<CameraCalibrator.View> views = new ArrayList<>();
        int iw = -1, ih = -1;
        for (int i = 0; i < images.size(); i++) {
            Path p = images.get(i);
            RgbU8 img = ImageFiles.read(p);
            if ((width != null && img.width != width) || (height != null && img.height != height))
                throw UsageErrors.of(spec, p + ": image is " + img.width + "×" + img.height + ", expected " + (width != null ? width : img.width) + "×" + (height != null ? height : img.height));
            if (iw < 0) { iw = img.width; ih = img.height; }
            else if (img.width != iw || img.height != ih) throw UsageErrors.of(spec, p + ": image is " + img.width + "×" + img.height + ", the first was " + iw + "×" + ih);
            SheetView v = SheetView.detect(det, s, img, sheetZ == null ? 0 : sheetZ.get(i));
            w.println(p + ": " + v.summary());
            views.add(v.toView(p.toString()));
        }
        CameraCalibrator.Options o = CameraCalibrator.Options.defaults().withFixedK(lensK).withFixedHeight(heightM).withFixedFov(fov)
                .withPrincipalPoint(fitPrincipalPoint).withMaxRms(maxRms)
                .withSheetOrigin(sheetOrigin == null ? null : new double[] {sheetOrigin.get(0), sheetOrigin.get(1), sheetOrigin.get(2)});
        CameraCalibrator.Result r;
        try {
            r = CameraCalibrator.calibrate(iw, ih, views, o);
        } catch (CalibrationException e) {
            spec.commandLine().getErr().println("pose calibrate: refused: " + e.getMessage());
            return ExitCodes.SOME_FAILED;
        }
        report(w, r);
        CameraFile.write(r.camera(), out);
        w.println("wrote " + out);
        return ExitCodes.OK;
    }

    static void report(PrintWriter w, CameraCalibrator.Result r) {
        for (String line : CalibrationReport.lines(r)) w.println(line);
    }
}

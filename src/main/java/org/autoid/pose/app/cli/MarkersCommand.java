package org.autoid.pose.app.cli;

import org.autoid.pose.adapter.pml.PmlFiles;
import org.autoid.pose.adapter.print.PdfSheet;
import org.autoid.pose.adapter.print.SvgSheet;
import org.autoid.pose.app.cli.options.ExitCodes;
import org.autoid.pose.app.cli.options.PolarityConverter;
import org.autoid.pose.app.cli.options.UsageErrors;
import org.autoid.pose.core.autoid.pml.PmlException;
import org.autoid.pose.core.calib.CalibrationSheet;
import org.autoid.pose.core.geometry.BoxDimensions;
import org.autoid.pose.core.print.BoxNet;
import org.autoid.pose.core.print.Drawing;
import org.autoid.pose.core.print.PageSize;
import org.autoid.pose.core.vision.Polarity;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;
import picocli.CommandLine;

import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;
import java.util.concurrent.Callable;
import javax.imageio.ImageIO;

/**
 * {@code pose markers --pml box.pml --out box.pdf|box.svg}: the box's six side markers as a cut-out
 * net at true scale; {@code --side N --module MM} one marker; {@code --calibration} the calibration sheet.
 */
@Command(name = "markers", mixinStandardHelpOptions = true,
        description = "Print side markers (marker.md) at true scale: a box's cut-out net (--pml), one marker (--side), or the calibration sheet (--calibration). PDF or SVG by the --out extension.")
public final class MarkersCommand implements Callable<Integer> {
    @Spec CommandLine.Model.CommandSpec spec;
    @Option(names = "--pml", paramLabel = "FILE", description = "The box's PML: Length, Width, Height and optionally Module (metres).") Path pml;
    @Option(names = "--side", paramLabel = "N", description = "Print only side N's marker (1..6), with --module or --pml.") Integer side;
    @Option(names = "--module", paramLabel = "MM", description = "Module in millimetres for --side (overrides the PML's).") Double moduleMm;
    @Option(names = "--calibration", description = "Print the calibration sheet (pose calibrate --sheet PAGE).") boolean calibration;
    @Option(names = "--polarity", paramLabel = "light|dark",
            converter = PolarityConverter.class,
            description = "light: light markers on dark faces (the paper's, default for boxes); dark: dark markers on light faces (default for --calibration).") Polarity polarity;
    @Option(names = "--page", defaultValue = "letter", paramLabel = "letter|a4", description = "Paper size (default ${DEFAULT-VALUE}).") String page;
    @Option(names = "--out", required = true, paramLabel = "FILE.pdf|FILE.svg") Path out;
    @Option(names = "--preview", paramLabel = "FILE.png", description = "Also write a PNG preview of the page (rendered from the PDF).") Path preview;
    @Option(names = "--preview-dpi", defaultValue = "50", paramLabel = "DPI") float previewDpi;

    @Override
    public Integer call() throws Exception {
        Drawing d = drawing();
        String name = out.getFileName().toString().toLowerCase(Locale.ROOT);
        if (name.endsWith(".pdf")) PdfSheet.write(d, out);
        else if (name.endsWith(".svg")) SvgSheet.write(d, out);
        else throw UsageErrors.of(spec, "--out must end in .pdf or .svg: " + out);
        if (preview != null) {
            Path tmpPdf = Files.createTempFile("pose-preview", ".pdf");
            try {
                PdfSheet.write(d, tmpPdf);
                BufferedImage img = PdfSheet.render(tmpPdf, previewDpi);
                if (!ImageIO.write(img, "png", preview.toFile())) throw UsageErrors.of(spec, "cannot write PNG " + preview);
            } finally {
                Files.deleteIfExists(tmpPdf);
            }
        }
        spec.commandLine().getErr().println("wrote " + out + " (" + d.title() + ", " + d.page().label() + ")");
        return ExitCodes.OK;
    }

    Drawing drawing() {
        PageSize p;
        try {
            p = PageSize.parse(page);
        } catch (IllegalArgumentException e) {
            throw UsageErrors.of(spec, e.getMessage());
        }
        boolean light;
        if (polarity == null) light = !calibration;
        else if (polarity == Polarity.AUTO) throw UsageErrors.of(spec, "--polarity must be light or dark for a printed sheet, was auto");
        else light = polarity == Polarity.LIGHT;
        if (calibration) {
            if (pml != null || side != null || moduleMm != null) throw UsageErrors.of(spec, "--calibration takes no --pml, --side or --module");
            return CalibrationSheet.of(p).draw(light);
        }
        if (side != null) {
            if (side < 1 || side > 6) throw UsageErrors.of(spec, "--side must be 1..6, was " + side);
            double u;
            if (moduleMm != null) u = moduleMm;
            else if (pml != null) u = box().module() * 1000;
            else throw UsageErrors.of(spec, "--side needs --module MM or --pml FILE");
            if (!(u > 0) || u > 100) throw UsageErrors.of(spec, "--module must be in (0, 100] mm, was " + u);
            return fit(() -> BoxNet.single(side, u, p, light));
        }
        if (moduleMm != null) throw UsageErrors.of(spec, "--module is for --side; a box's module comes from its PML or the default rule");
        if (pml == null) throw UsageErrors.of(spec, "give --pml FILE (the box's net), --side N --module MM, or --calibration");
        BoxDimensions b = box();
        return fit(() -> BoxNet.draw(b, p, light));
    }

    private BoxDimensions box() {
        try {
            return PmlFiles.load(pml).dimensions();
        } catch (PmlException | IllegalArgumentException e) {
            throw UsageErrors.of(spec, e.getMessage());
        }
    }

    private Drawing fit(java.util.function.Supplier<Drawing> s) {
        try {
            return s.get();
        } catch (IllegalArgumentException e) {
            throw UsageErrors.of(spec, e.getMessage());
        }
    }
}

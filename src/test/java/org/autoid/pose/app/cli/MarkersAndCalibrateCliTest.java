package org.autoid.pose.app.cli;

import org.apache.pdfbox.Loader;
import org.apache.pdfbox.pdmodel.PDDocument;
import org.autoid.pose.adapter.files.CameraFile;
import org.autoid.pose.adapter.image.ImageFiles;
import org.autoid.pose.app.cli.options.ExitCodes;
import org.autoid.pose.core.calib.CalibrationViews;
import org.autoid.pose.core.geometry.CameraParams;
import org.autoid.pose.core.sim.SheetRenderer;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import picocli.CommandLine;

import java.awt.image.BufferedImage;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import javax.imageio.ImageIO;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

/** {@code pose markers} and {@code pose calibrate} end to end through the command line. */
class MarkersAndCalibrateCliTest {
    @TempDir static Path dir;
    static Path pml, bigPml;
    static List<String> views = new ArrayList<>();
    static final CameraParams CAM = CameraParams.paperRig();
    static final double[] Z = {0, 0, 0.05, 0, 0.05};

    @BeforeAll
    static void files() throws Exception {
        pml = dir.resolve("box.pml");
        Files.writeString(pml, "<PML><MSR LABEL=\"Length\" M=\"1\">0.10</MSR><MSR LABEL=\"Width\" M=\"1\">0.05</MSR>"
                + "<MSR LABEL=\"Height\" M=\"1\">0.05</MSR><MSR LABEL=\"Module\" M=\"1\">0.005</MSR></PML>");
        bigPml = dir.resolve("big.pml");
        Files.writeString(bigPml, "<PML><MSR LABEL=\"Length\" M=\"1\">0.40</MSR><MSR LABEL=\"Width\" M=\"1\">0.30</MSR>"
                + "<MSR LABEL=\"Height\" M=\"1\">0.20</MSR></PML>");
        double[] fp = CalibrationViews.footprint(CAM);
        for (int i = 0; i < Z.length; i++) {
            double[] s = CalibrationViews.SPREAD[i];
            double shrink = (CAM.heightM() - Z[i]) / CAM.heightM();
            SheetRenderer.Result r = SheetRenderer.render(CalibrationViews.spec(CAM, fp[0] + s[0] * fp[2] * shrink, fp[1] + s[1] * fp[3] * shrink, s[2], Z[i], 40 + i));
            Path p = dir.resolve("cal" + i + ".png");
            ImageFiles.write(r.image(), p);
            views.add(p.toString());
        }
    }

    record Run(int exit, String out, String err) {}

    static Run run(String... args) {
        StringWriter out = new StringWriter(), err = new StringWriter();
        CommandLine cl = PoseCommand.commandLine();
        cl.setOut(new PrintWriter(out, true));
        cl.setErr(new PrintWriter(err, true));
        int code = cl.execute(args);
        return new Run(code, out.toString(), err.toString());
    }

    @Test
    void markersWritesPdfAndSvgNetsSingleMarkersAndTheCalibrationSheet() throws Exception {
        Path pdf = dir.resolve("box.pdf"), svg = dir.resolve("box.svg"), one = dir.resolve("one.svg"), cal = dir.resolve("cal.pdf"), png = dir.resolve("cal.png");
        assertThat(run("markers", "--pml", pml.toString(), "--out", pdf.toString()).exit()).isZero();
        try (PDDocument d = Loader.loadPDF(pdf.toFile())) {
            assertThat(d.getNumberOfPages()).isEqualTo(1);
            assertThat(d.getPage(0).getMediaBox().getWidth() * 25.4 / 72).isCloseTo(215.9, within(0.01));
        }
        assertThat(run("markers", "--pml", pml.toString(), "--out", svg.toString(), "--page", "a4", "--polarity", "dark").exit()).isZero();
        assertThat(Files.readString(svg)).contains("width=\"210mm\"").contains("class=\"fold\"");
        assertThat(run("markers", "--side", "3", "--module", "10", "--out", one.toString()).exit()).isZero();
        assertThat(Files.readString(one)).contains("class=\"marker\" data-side=\"3\" x=\"").contains("width=\"70\" height=\"30\"");
        Run c = run("markers", "--calibration", "--out", cal.toString(), "--page", "a4", "--preview", png.toString());
        assertThat(c.exit()).as(c.err()).isZero();
        BufferedImage img = ImageIO.read(png.toFile());
        assertThat(img.getWidth()).isCloseTo((int) Math.round(210 / 25.4 * 50), within(1));
        try (PDDocument d = Loader.loadPDF(cal.toFile())) {
            assertThat(d.getPage(0).getMediaBox().getHeight() * 25.4 / 72).isCloseTo(297, within(0.01));
        }
    }

    @Test
    void markersRefusesWhatCannotBePrintedWithExitTwo() {
        Run big = run("markers", "--pml", bigPml.toString(), "--out", dir.resolve("big.pdf").toString());
        assertThat(big.exit()).isEqualTo(ExitCodes.USAGE);
        assertThat(big.err()).contains("does not fit").contains("--side");
        assertThat(Files.exists(dir.resolve("big.pdf"))).isFalse();
        assertThat(run("markers", "--pml", pml.toString(), "--out", dir.resolve("box.txt").toString()).err()).contains(".pdf or .svg");
        assertThat(run("markers", "--side", "7", "--module", "5", "--out", dir.resolve("x.svg").toString()).exit()).isEqualTo(ExitCodes.USAGE);
        assertThat(run("markers", "--side", "2", "--out", dir.resolve("x.svg").toString()).err()).contains("--module");
        assertThat(run("markers", "--calibration", "--page", "legal", "--out", dir.resolve("x.svg").toString()).err()).contains("letter or a4");
    }

    @Test
    void calibrateFitsTheCameraFromRenderedPhotos() throws Exception {
        Path out = dir.resolve("camera.json");
        List<String> args = new ArrayList<>(List.of("calibrate", "--sheet", "letter", "--sheet-z", "0,0,0.05,0,0.05", "--width", "320", "--height", "240", "--out", out.toString(), "--images"));
        args.addAll(views);
        Run r = run(args.toArray(String[]::new));
        assertThat(r.exit()).as(r.err()).isZero();
        assertThat(r.out()).contains("reprojection RMS").contains("height_m").contains("±").contains("view 5: sheet at");
        CameraParams c = CameraFile.read(out);
        assertThat(c.heightM()).isCloseTo(CAM.heightM(), within(0.001));
        assertThat(c.tiltXDeg()).isCloseTo(CAM.tiltXDeg(), within(0.1));
        assertThat(c.fovXDeg()).isCloseTo(CAM.fovXDeg(), within(0.1));
        assertThat(c.lensK()).isCloseTo(CAM.lensK(), within(0.005));
    }

    @Test
    void calibrateRefusesWithAReason() {
        Path out = dir.resolve("refused.json");
        Run one = run("calibrate", "--sheet", "letter", "--out", out.toString(), "--images", views.get(0));
        assertThat(one.exit()).isEqualTo(ExitCodes.SOME_FAILED);
        assertThat(one.err()).contains("refused").contains("one view");
        assertThat(Files.exists(out)).isFalse();
        // All flat views of a camera tilted 5°: height and field of view cannot be told apart.
        Run flat = run("calibrate", "--sheet", "letter", "--out", out.toString(), "--images", views.get(0), views.get(1), views.get(3));
        assertThat(flat.exit()).isEqualTo(ExitCodes.SOME_FAILED);
        assertThat(flat.err()).contains("do not constrain").contains("height_m");
        assertThat(run("calibrate", "--sheet", "b5", "--out", out.toString(), "--images", views.get(0)).exit()).isEqualTo(ExitCodes.USAGE);
        assertThat(run("calibrate", "--sheet", "letter", "--width", "640", "--out", out.toString(), "--images", views.get(0)).err()).contains("expected 640");
    }
}

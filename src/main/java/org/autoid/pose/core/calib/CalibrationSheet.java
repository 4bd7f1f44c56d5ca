package org.autoid.pose.core.calib;

import org.autoid.pose.core.print.BoxNet;
import org.autoid.pose.core.print.Drawing;
import org.autoid.pose.core.print.MarkerArt;
import org.autoid.pose.core.print.PageSize;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

/**
 * The calibration sheet: a fixed grid of side markers (marker.md) whose positions the calibrator
 * regenerates from the page name, so no sidecar file has to travel with the photos.
 *
 * <p>Layout (the same on letter and A4): module 6 mm; 4 columns × 8 rows, pitch 48 mm across and
 * 30 mm down; every marker reads left to right (its x axis along the page's width). Sheet frame:
 * origin at the centre of the grid, X to the right along the page's width, Y toward the page's top
 * edge, metres; the sheet lies printed side up, so Z is up. Column c (0..3, left to right) and row
 * r (0..7, top to bottom) hold side {@code 1 + (c + 2r) mod 6} centred at
 * X = (c − 1.5) · 48 mm, Y = (3.5 − r) · 30 mm: every code appears 5 or 6 times, never closer than
 * 90 mm to a marker with the same code.
 */
public final class CalibrationSheet {
    public static final double MODULE_M = 0.006, PITCH_X_M = 0.048, PITCH_Y_M = 0.030;
    public static final int COLUMNS = 4, ROWS = 8;

    /** One marker: its side code and centre in the sheet frame (metres); its x axis is the sheet's +X. */
    public record Placed(int index, int side, double x, double y) {}

    private final PageSize page;
    private final List<Placed> markers;

    private CalibrationSheet(PageSize page) {
        this.page = page;
        List<Placed> m = new ArrayList<>();
        for (int r = 0; r < ROWS; r++)
            for (int c = 0; c < COLUMNS; c++)
                m.add(new Placed(m.size(), 1 + (c + 2 * r) % 6, (c - (COLUMNS - 1) / 2.0) * PITCH_X_M, ((ROWS - 1) / 2.0 - r) * PITCH_Y_M));
        markers = List.copyOf(m);
    }

    public static CalibrationSheet of(PageSize page) { return new CalibrationSheet(page); }

    public PageSize page() { return page; }
    public List<Placed> markers() { return markers; }
    public double module() { return MODULE_M; }

    /** Marker point (modules, marker frame) of marker {@code m} in the sheet frame (metres). */
    public double[] sheetPoint(Placed m, double mx, double my) {
        return new double[] {m.x + mx * MODULE_M, m.y + my * MODULE_M};
    }

    /** Size of the grid's print (markers with their 1u quiet zone), metres: (width, height). */
    public static double[] gridSize() {
        return new double[] {(COLUMNS - 1) * PITCH_X_M + 9 * MODULE_M, (ROWS - 1) * PITCH_Y_M + 5 * MODULE_M};
    }

    /**
     * The printable page. {@code lightPrint} false (the default for this sheet): black markers on
     * the white paper; true: white markers on a black panel that leaves a 1u quiet zone round the grid.
     */
    public Drawing draw(boolean lightPrint) {
        return draw(lightPrint, "fit the camera to them (the " + page.label() + " sheet)");
    }

    /**
     * The printable page, its how-to line ending in {@code fitWith}: how the front end that prints
     * it fits the camera to the views (the command line: its calibrate command).
     */
    public Drawing draw(boolean lightPrint, String fitWith) {
        double[] g = gridSize();
        double gw = g[0] * 1000, gh = g[1] * 1000;
        double availH = page.heightMm - 2 * PageSize.MARGIN_MM - BoxNet.FOOTER_MM;
        if (gw > page.widthMm - 2 * PageSize.MARGIN_MM + 1e-9 || gh > availH + 1e-9)
            throw new IllegalStateException("the calibration grid does not fit a " + page.label() + " page");
        // Grid centre on the page (mm, y down): centred across, at the top margin.
        double ox = page.widthMm / 2, oy = PageSize.MARGIN_MM + gh / 2;
        Drawing d = new Drawing(page);
        if (lightPrint) d.rect(ox - gw / 2, oy - gh / 2, gw, gh, MarkerArt.DARK, "face", 0);
        for (Placed m : markers)
            MarkerArt.draw(d, m.side, ox + m.x * 1000, oy - m.y * 1000, MODULE_M * 1000, MarkerArt.Dir.RIGHT, lightPrint);
        double foot = PageSize.MARGIN_MM + gh + 4;
        d.text(PageSize.MARGIN_MM, foot + 3, 3.0, 0, String.format(Locale.ROOT,
                "pose calibration sheet (%s): %d markers, module %.0f mm, pitch %.0f x %.0f mm. Print at 100 %% (actual size).",
                page.label(), markers.size(), MODULE_M * 1000, PITCH_X_M * 1000, PITCH_Y_M * 1000));
        d.text(PageSize.MARGIN_MM, foot + 7, 2.6, 0, "Lay it flat on the table, take several views with the sheet in different places: " + fitWith);
        d.rect(PageSize.MARGIN_MM, foot + 9.5, 50, 1.5, 0, "scalebar", 0);
        d.text(PageSize.MARGIN_MM + 52, foot + 11, 2.6, 0, "50 mm: measure it to check the scale");
        d.title("pose calibration sheet (" + page.label() + ")");
        return d;
    }
}

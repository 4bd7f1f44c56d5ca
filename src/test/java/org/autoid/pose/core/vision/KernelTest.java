package org.autoid.pose.core.vision;

import org.autoid.pose.core.vision.image.GrayU8;
import org.autoid.pose.core.vision.image.RgbU8;
import org.junit.jupiter.api.Test;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

/** Each kernel against values worked out by hand. */
class KernelTest {

    static GrayU8 fromRows(String... rows) {
        GrayU8 g = new GrayU8(rows[0].length(), rows.length);
        for (int y = 0; y < rows.length; y++)
            for (int x = 0; x < rows[y].length(); x++) g.set(x, y, rows[y].charAt(x) == '#' ? 255 : 0);
        return g;
    }

    @Test
    void grayUsesNtscWeightsAndFillsHistogram() {
        RgbU8 c = new RgbU8(3, 1);
        c.set(0, 0, 255, 0, 0);
        c.set(1, 0, 0, 255, 0);
        c.set(2, 0, 10, 200, 30);
        GrayU8 g = new GrayU8(3, 1);
        int[] hist = new int[256];
        GrayConverter.convert(c, g, hist);
        assertThat(g.get(0, 0)).isEqualTo((int) Math.round(0.299 * 255));   // 76
        assertThat(g.get(1, 0)).isEqualTo((int) Math.round(0.587 * 255));   // 150
        assertThat(g.get(2, 0)).isEqualTo((int) Math.round(0.299 * 10 + 0.587 * 200 + 0.114 * 30));
        assertThat(hist[76]).isEqualTo(1);
        assertThat(hist[150]).isEqualTo(1);
        assertThat(java.util.Arrays.stream(hist).sum()).isEqualTo(3);
    }

    @Test
    void regionGrayWritesOnlyItsRectangleAndReturnsItsBrightestValue() {
        // The coarse levels' glare check (issue 16, p16w): the window's brightest gray value, not the frame's.
        java.util.SplittableRandom rng = new java.util.SplittableRandom(17);
        byte[] data = new byte[12 * 40 + 3];
        rng.nextBytes(data);
        RgbU8 c = new RgbU8(data, 12, 12, 40, 3);
        GrayU8 full = new GrayU8(12, 12), g = new GrayU8(12, 12);
        GrayConverter.convert(c, full, null);
        java.util.Arrays.fill(g.data, (byte) 7);
        int max = GrayConverter.convertRegion(c, g, 2, 3, 9, 8), expected = 0;
        for (int y = 0; y < 12; y++)
            for (int x = 0; x < 12; x++) {
                boolean inside = x >= 2 && x < 9 && y >= 3 && y < 8;
                assertThat(g.get(x, y)).as("pixel %d,%d", x, y).isEqualTo(inside ? full.get(x, y) : 7);
                if (inside) expected = Math.max(expected, full.get(x, y));
            }
        assertThat(max).isEqualTo(expected);
        assertThat(GrayConverter.convertRegion(c, g, 4, 4, 4, 9)).isZero();
    }

    @Test
    void decimatedGrayIsEveryStepthPixelOfEveryStepthRowWithItsHistogram() {
        // 23 x 14 with a pseudo-random colour per pixel, a row stride with padding, steps 1 to 6.
        java.util.SplittableRandom rng = new java.util.SplittableRandom(16);
        byte[] data = new byte[14 * 80 + 5];
        rng.nextBytes(data);
        RgbU8 c = new RgbU8(data, 23, 14, 80, 5);
        GrayU8 full = new GrayU8(23, 14);
        int[] fullHist = new int[256];
        GrayConverter.convert(c, full, fullHist);
        assertThat(java.util.Arrays.stream(fullHist).sum()).isEqualTo(23 * 14);
        for (int step = 1; step <= 6; step++) {
            GrayU8 g = new GrayU8(23 / step, 14 / step);
            int[] hist = new int[256], expected = new int[256], scratch = new int[GrayConverter.SCRATCH];
            java.util.Arrays.fill(scratch, 77); // any content
            GrayConverter.convertDecimated(c, step, g, hist, scratch);
            for (int y = 0; y < g.height; y++)
                for (int x = 0; x < g.width; x++) {
                    assertThat(g.get(x, y)).as("step %d pixel %d,%d", step, x, y).isEqualTo(full.get(step * x, step * y));
                    expected[full.get(step * x, step * y)]++;
                }
            assertThat(hist).as("step %d histogram", step).isEqualTo(expected);
        }
        int step = 4;
        assertThatThrownBy(() -> GrayConverter.convertDecimated(c, step, new GrayU8(6, 3), new int[256], new int[GrayConverter.SCRATCH]))
                .hasMessageContaining("1/4");
    }

    @Test
    void bimodalHistogramThresholdSitsInTheValley() {
        int[] h = new int[256];
        // Two Gaussian-ish peaks at 50 and 200, empty between 80 and 170.
        for (int i = 0; i < 256; i++) h[i] = (int) (1000 * Math.exp(-(i - 50) * (i - 50) / 50.0) + 400 * Math.exp(-(i - 200) * (i - 200) / 50.0));
        ThresholdSelector.Choice c = ThresholdSelector.select(h);
        assertThat(c.method()).isEqualTo(ThresholdSelector.Method.BIMODAL_VALLEY);
        assertThat(c.peakLow()).isBetween(48, 52);
        assertThat(c.peakHigh()).isBetween(198, 202);
        // The valley floor runs from about 72 to 178: its middle is 125.
        assertThat(c.value()).isBetween(115, 135);
    }

    @Test
    void unimodalHistogramFallsBackToOtsu() {
        int[] h = new int[256];
        for (int i = 0; i < 256; i++) h[i] = 100; // flat: no peaks at all
        ThresholdSelector.Choice c = ThresholdSelector.select(h);
        assertThat(c.method()).isEqualTo(ThresholdSelector.Method.OTSU);
        assertThat(c.value()).isBetween(125, 129);
    }

    @Test
    void otsuOfTwoSpikesSplitsThem() {
        int[] h = new int[256];
        h[40] = 700; h[180] = 300;
        int t = ThresholdSelector.otsu(h);
        assertThat(t).isBetween(40, 179);
    }

    @Test
    void labellingJoinsCornerNeighboursAndSeparatesOthers() {
        GrayU8 g = fromRows(
                "#.......",
                ".#...##.",
                "..#..##.",
                "........",
                "#.#.#...");
        PixelCollections pc = new CollectionLabeler().label(g, true, 127, null, new PixelCollections());
        // Diagonal line (3 px, corner-connected) + 2×2 square + three isolated pixels.
        assertThat(pc.count()).isEqualTo(5);
        int diag = labelAt(pc, 0, 0), square = labelAt(pc, 5, 1);
        assertThat(pc.area(diag)).isEqualTo(3);
        assertThat(pc.area(square)).isEqualTo(4);
        assertThat(pc.minX(square)).isEqualTo(5);
        assertThat(pc.maxX(square)).isEqualTo(6);
        assertThat(pc.minY(square)).isEqualTo(1);
        assertThat(pc.maxY(square)).isEqualTo(2);
        assertThat(pc.centroidX(square)).isCloseTo(6.0, within(1e-12));
        assertThat(pc.centroidY(square)).isCloseTo(2.0, within(1e-12));
        assertThat(pc.centroidX(diag)).isCloseTo(1.5, within(1e-12));
    }

    @Test
    void uShapeMergesLateAndKeepsOneLabel() {
        // The two arms are separate until the last row joins them: union-find must merge them.
        GrayU8 g = fromRows(
                "#...#",
                "#...#",
                "#####");
        PixelCollections pc = new CollectionLabeler().label(g, true, 127, null, new PixelCollections());
        assertThat(pc.count()).isEqualTo(1);
        assertThat(pc.area(0)).isEqualTo(9);
    }

    @Test
    void darkForegroundLabelsTheComplement() {
        GrayU8 g = fromRows("##.##", "#...#", "#####");
        PixelCollections pc = new CollectionLabeler().label(g, false, 127, null, new PixelCollections());
        assertThat(pc.count()).isEqualTo(1);
        assertThat(pc.area(0)).isEqualTo(4);
    }

    @Test
    void momentsOfAnAxisAlignedRectangle() {
        GrayU8 g = new GrayU8(40, 20);
        for (int y = 5; y < 11; y++) for (int x = 3; x < 17; x++) g.set(x, y, 255); // 14 × 6
        PixelCollections pc = new CollectionLabeler().label(g, true, 127, null, new PixelCollections());
        double[] m = pc.centralMoments(0);
        // Discrete rectangle of n pixels: variance (n² - 1) / 12.
        assertThat(m[0]).isCloseTo((14 * 14 - 1) / 12.0, within(1e-9));
        assertThat(m[1]).isCloseTo(0, within(1e-9));
        assertThat(m[2]).isCloseTo((6 * 6 - 1) / 12.0, within(1e-9));
        assertThat(pc.centroidX(0)).isCloseTo(10.0, within(1e-12));
        assertThat(pc.centroidY(0)).isCloseTo(8.0, within(1e-12));
    }

    @Test
    void holeFillingGivesTheSolidBarAndCountsHoles() {
        GrayU8 g = fromRows(
                "..........",
                ".########.",
                ".#..#.#.#.",
                ".########.",
                "..........");
        PixelCollections pc = new CollectionLabeler().label(g, true, 127, null, new PixelCollections());
        assertThat(pc.count()).isEqualTo(1);
        FilledBar bar = new HoleFiller().fill(pc, 0);
        assertThat(bar.holes()).isEqualTo(3);
        assertThat(bar.area()).isEqualTo(24);
        assertThat(bar.cx()).isCloseTo(5.0, within(1e-12));
        assertThat(bar.cy()).isCloseTo(2.5, within(1e-12));
        assertThat(bar.theta()).isCloseTo(0, within(1e-12));
    }

    @Test
    void leastSecondMomentAngleOfARotatedBar() {
        // θ = ½·atan2(2μxy, μxx − μyy) for a bar along the image diagonal (y down): +45°.
        FilledBar b = FilledBar.fromMoments(100, 0, 0, 0, 5, 4, 5);
        assertThat(Math.toDegrees(b.theta())).isCloseTo(45, within(1e-9));
        FilledBar c = FilledBar.fromMoments(100, 0, 0, 0, 5, -4, 5);
        assertThat(Math.toDegrees(c.theta())).isCloseTo(-45, within(1e-9));
        // Solid L×W rectangle: μ = L²/12, W²/12 → extents recovered exactly.
        FilledBar d = FilledBar.fromMoments(21, 0, 0, 0, 49 / 12.0, 0, 9 / 12.0);
        assertThat(d.length()).isCloseTo(7, within(1e-12));
        assertThat(d.width()).isCloseTo(3, within(1e-12));
    }

    @Test
    void localThresholdFollowsAGradient() {
        GrayU8 g = new GrayU8(96, 96);
        // Background ramps from 20 to 140 left to right; a stripe 60 levels above it.
        for (int y = 0; y < 96; y++)
            for (int x = 0; x < 96; x++) g.set(x, y, 20 + x * 120 / 95 + ((y / 6) % 2 == 0 ? 60 : 0));
        LocalThreshold lt = new LocalThreshold();
        lt.compute(g, 16, 127, 30);
        for (int y = 0; y < 96; y += 7)
            for (int x = 0; x < 96; x += 5) {
                boolean stripe = (y / 6) % 2 == 0;
                assertThat(g.get(x, y) > lt.threshold(x, y)).as("pixel %d,%d", x, y).isEqualTo(stripe);
            }
    }

    @Test
    void meanTileThresholdKeepsBothSidesOfAHardShadowEdge() {
        GrayU8 g = new GrayU8(96, 96);
        // Stripes 230 on 40, and at x >= 50 the same in a 60 % shadow: 92 on 16.
        for (int y = 0; y < 96; y++)
            for (int x = 0; x < 96; x++) {
                int v = (y / 4) % 2 == 0 ? 230 : 40;
                g.set(x, y, x >= 50 ? v * 4 / 10 : v);
            }
        LocalThreshold lt = new LocalThreshold();
        lt.compute(g, 16, 127, 30, true);
        int wrong = 0;
        for (int y = 0; y < 96; y++)
            for (int x = 0; x < 96; x++) if ((g.get(x, y) > lt.threshold(x, y)) != ((y / 4) % 2 == 0)) wrong++;
        assertThat(wrong).isZero();
        // The min/max mid-level puts the shaded stripes next to the edge under the threshold.
        lt.compute(g, 16, 127, 30, false);
        int wrongMinMax = 0;
        for (int y = 0; y < 96; y++)
            for (int x = 0; x < 96; x++) if ((g.get(x, y) > lt.threshold(x, y)) != ((y / 4) % 2 == 0)) wrongMinMax++;
        assertThat(wrongMinMax).isPositive();
    }

    @Test
    void homographyMapsTheFourCornersExactly() {
        double[] src = {-3.5, -1.5, 3.5, -1.5, 3.5, 1.5, -3.5, 1.5};
        double[] dst = {10, 20, 80, 25, 78, 50, 12, 48};
        Homography h = Homography.fit(src, dst);
        double[] o = new double[2];
        for (int i = 0; i < 4; i++) {
            h.map(src[2 * i], src[2 * i + 1], o);
            assertThat(o[0]).isCloseTo(dst[2 * i], within(1e-9));
            assertThat(o[1]).isCloseTo(dst[2 * i + 1], within(1e-9));
        }
    }

    private static int labelAt(PixelCollections pc, int x, int y) {
        for (int r = 0; r < pc.runCount(); r++)
            if (pc.runY(r) == y && pc.runStart(r) <= x && pc.runEnd(r) >= x) return pc.runLabel(r);
        throw new AssertionError("no run at " + x + "," + y);
    }
}
